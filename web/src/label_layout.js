// Label placement without overprinting, shared by the scene and the charts. Each label offers
// candidate boxes in the order its reader prefers (above its thing, then below, then beside);
// it takes the first one that stays inside the bounds and meets no box taken before it. Labels
// are placed in priority order, so the important ones keep their preferred place. What was
// placed is kept for the browser test, which checks that no two labels intersect.
"use strict";

/** Whether two boxes {x, y, w, h} (top-left corner and size, one pixel space) overlap. */
function boxesIntersect(a, b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

class LabelLayout {
  /** `bounds` {x, y, w, h}: where labels must stay (null: anywhere). */
  constructor(bounds = null) {
    this.bounds = bounds;
    this.taken = [];
    this.placed = [];
  }

  /** An area no label may cover (a disc a label would hide, say). */
  block(box) {
    this.taken.push(box);
  }

  fits(box) {
    const b = this.bounds;
    if (b && (box.x < b.x || box.y < b.y || box.x + box.w > b.x + b.w || box.y + box.h > b.y + b.h)) return false;
    return !this.taken.some((t) => boxesIntersect(t, box));
  }

  /** The first candidate that fits, now taken and recorded with `info`; null if none fits. */
  place(candidates, info = {}) {
    const box = candidates.find((c) => this.fits(c));
    if (!box) return null;
    this.taken.push(box);
    this.placed.push({ ...info, x: box.x, y: box.y, w: box.w, h: box.h });
    return box;
  }
}

/**
 * Candidate boxes of size w x h around an anchor (ax, ay) that is `clear` px in radius: above,
 * below, right, left, then the four diagonals, then the same again farther out (on the anchor
 * itself first when clear is 0).
 */
function labelCandidates(ax, ay, w, h, clear) {
  // Nothing to keep clear of (a region's name at its centre): on the anchor first.
  const boxes = clear === 0 ? [{ x: ax - w / 2, y: ay - h / 2, w, h }] : [];
  for (const r of [clear, clear + h + 2, clear + 2 * h + 4]) {
    const centres = [
      [ax, ay - r - h / 2],
      [ax, ay + r + h / 2],
      [ax + r + w / 2, ay],
      [ax - r - w / 2, ay],
      [ax + r * 0.7 + w / 2, ay - r * 0.7 - h / 2],
      [ax - r * 0.7 - w / 2, ay - r * 0.7 - h / 2],
      [ax + r * 0.7 + w / 2, ay + r * 0.7 + h / 2],
      [ax - r * 0.7 - w / 2, ay + r * 0.7 + h / 2],
    ];
    for (const [cx, cy] of centres) boxes.push({ x: cx - w / 2, y: cy - h / 2, w, h });
  }
  return boxes;
}

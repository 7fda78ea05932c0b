// The animation clock: the current time, play/pause at a chosen speed, and the controls that
// drive it (play button, time slider, speed menu, keyboard). Views subscribe with onChange.
"use strict";

class Playback {
  constructor(startTime, endTime) {
    this.startTime = startTime;
    this.endTime = endTime;
    this.time = startTime;
    this.speed = 4;
    this.playing = false;
    this.listeners = [];
    this.lastFrame = null;
    this.tick = this.tick.bind(this);
  }

  onChange(listener) {
    this.listeners.push(listener);
  }

  notify() {
    for (const listener of this.listeners) listener(this.time, this);
  }

  setTime(t) {
    this.time = Math.min(this.endTime, Math.max(this.startTime, t));
    this.notify();
  }

  play() {
    if (this.playing) return;
    if (this.time >= this.endTime) this.time = this.startTime;
    this.playing = true;
    this.lastFrame = null;
    requestAnimationFrame(this.tick);
    this.notify();
  }

  pause() {
    this.playing = false;
    this.notify();
  }

  toggle() {
    if (this.playing) this.pause();
    else this.play();
  }

  tick(now) {
    if (!this.playing) return;
    if (this.lastFrame !== null) {
      // Wall-clock seconds times the speed; a long gap (a hidden tab) does not jump ahead.
      const elapsed = Math.min(0.1, (now - this.lastFrame) / 1000);
      this.time = Math.min(this.endTime, this.time + elapsed * this.speed);
      if (this.time >= this.endTime) this.playing = false;
      this.notify();
    }
    this.lastFrame = now;
    if (this.playing) requestAnimationFrame(this.tick);
  }

  /** Connects the page's controls (ids in report.html). */
  bindControls(doc) {
    const button = doc.getElementById("play");
    const slider = doc.getElementById("time-slider");
    const speed = doc.getElementById("speed");
    const readout = doc.getElementById("time-readout");
    slider.min = String(this.startTime);
    slider.max = String(this.endTime);
    slider.step = "any";
    button.addEventListener("click", () => this.toggle());
    slider.addEventListener("input", () => this.setTime(Number(slider.value)));
    speed.value = String(this.speed);
    speed.addEventListener("change", () => {
      this.speed = Number(speed.value);
    });
    doc.addEventListener("keydown", (e) => {
      if (e.target && (e.target.tagName === "INPUT" || e.target.tagName === "SELECT")) {
        if (e.target !== slider) return;
      }
      if (e.key === " ") {
        e.preventDefault();
        this.toggle();
      } else if (e.key === "ArrowRight") {
        this.setTime(this.time + (e.shiftKey ? 10 : 1));
      } else if (e.key === "ArrowLeft") {
        this.setTime(this.time - (e.shiftKey ? 10 : 1));
      }
    });
    this.onChange((t) => {
      button.textContent = this.playing ? "❚❚ Pause" : "▶ Play";
      button.setAttribute("aria-pressed", this.playing ? "true" : "false");
      if (Number(slider.value) !== t) slider.value = String(t);
      readout.textContent = `t = ${t.toFixed(2)} s / ${this.endTime.toFixed(1)} s`;
    });
    this.notify();
  }
}

#!/usr/bin/env bash
# What `cbfstl batch -j 1` spends beside its episodes, from one profile of one run: the CPU
# samples (perf, user and kernel) inside the episodes (loading each episode's scenario and
# running it, what BM_EpisodesInProcess times) against the rest (the suite's loading, the
# records, the aggregates, the process). Both shares come from the same seconds of the same
# process, so the VM's fast and slow phases (docs/performance.md) move them alike, where two
# separate timings differ by several per cent from one run to the next.
# Usage: scripts/batch-overhead.sh [CLI [SUITE]]  (default build/bench/apps/cbfstl/cbfstl,
#        suites/real-crowds.yaml; run from the source directory, which has ../shared)
set -euo pipefail
cli=${1:-build/bench/apps/cbfstl/cbfstl}
suite=${2:-suites/real-crowds.yaml}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
perf record -q -F 400 --call-graph dwarf,65528 -o "$work/perf.data" \
  "$cli" batch "$suite" --out "$work/out" -j 1 >/dev/null 2>&1
perf script -i "$work/perf.data" -F ip,sym 2>/dev/null >"$work/stacks.txt"
python3 - "$work/stacks.txt" <<'PY'
import re
import sys

samples, stack = [], []
for line in open(sys.argv[1]):
    if line.strip():
        stack.append(line.split(None, 1)[-1].strip())
    elif stack:
        samples.append(stack)
        stack = []
if stack:
    samples.append(stack)

# A sample's part is the first of these its stack matches. The unwinder gives up on the
# deepest stacks (yaml-cpp's parser, the track reader under the scenario loader): they lose
# their root and are counted by their leaf, which only an episode's loading reaches.
parts = [
    ("episodes", r"io::run_scenario|io::load_episode|read_pedestrians|YAML::(Scanner|Parser|RegEx|Stream)"),
    ("suite loading", r"io::load_suite"),
    # What a worker does beside its episode (run_one, all of it but the episode) is its record.
    ("records", r"run_one|write_file_atomically|write_and_rename|episode_result_json|sync_directory"),
    ("aggregates", r"write_aggregates|read_episode_results"),
]
counts = {name: 0 for name, _ in parts}
counts["rest (start, exit, threads)"] = 0
for stack in samples:
    for name, pattern in parts:
        if any(re.search(pattern, frame) for frame in stack):
            counts[name] += 1
            break
    else:
        counts["rest (start, exit, threads)"] += 1
episodes = counts["episodes"]
if episodes == 0:
    sys.exit("no sample in the episodes: is perf allowed to sample this process?")
print(f"{len(samples)} samples, {episodes} in the episodes")
for name, count in counts.items():
    if name != "episodes":
        print(f"  {name:28s} {count:6d}  {100.0 * count / episodes:5.2f} % of the episodes")
print(f"overhead: {100.0 * (len(samples) - episodes) / episodes:.2f} % of the episodes")
PY

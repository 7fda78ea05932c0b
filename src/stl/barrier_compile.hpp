#pragma once
// The fragment check and the compilation of a specification into tasks over one tape
// (docs/design/stl-barrier.md).

#include <vector>

#include "cbfstl/stl/barrier.hpp"
#include "stl/barrier_tape.hpp"

namespace cbfstl::stl::internal {

/// A literal of a task's psi: h = sign * value(node).
struct Literal {
  int node = 0;
  double sign = 1.0;
};

struct CompiledTask {
  TaskInfo info;
  int node_begin = 0;  // the task's tape nodes
  int node_end = 0;
  int literal_begin = 0;  // its literals
  int literal_end = 0;
};

struct CompiledProgram {
  Tape tape;
  std::vector<Literal> literals;
  std::vector<CompiledTask> tasks;
};

/// Throws BarrierCompileError naming the first sub-formula outside the fragment.
[[nodiscard]] CompiledProgram compile_program(const Specification& spec,
                                              const BarrierSettings& settings);

}  // namespace cbfstl::stl::internal

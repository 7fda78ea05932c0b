cbfstl_add_module(stl
  SOURCES
    expression.cpp
    formula.cpp
    lexer.cpp
    monitor.cpp
    online_monitor.cpp
    parser.cpp
    suggest.cpp
    trace.cpp
    vocabulary.cpp
    barrier.cpp
    barrier_compile.cpp
    barrier_settings.cpp
    ramp.cpp
    barrier_tape.cpp
    preflight.cpp
  DEPS Eigen3::Eigen)

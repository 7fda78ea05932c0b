cbfstl_add_module(control
  SOURCES controller.cpp liveness.cpp settings.cpp setting_warnings.cpp step_aside.cpp
    step_result.cpp
  DEPS cbfstl::cbf cbfstl::qp cbfstl::model Eigen3::Eigen)

cbfstl_add_module(control
  SOURCES controller.cpp settings.cpp step_result.cpp
  DEPS cbfstl::cbf cbfstl::qp cbfstl::model Eigen3::Eigen)

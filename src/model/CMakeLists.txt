cbfstl_add_module(model SOURCES robot_model.cpp omni3.cpp single_integrator.cpp DEPS Eigen3::Eigen)

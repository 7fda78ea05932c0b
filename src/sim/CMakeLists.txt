cbfstl_add_module(sim
  SOURCES world.cpp suggest.cpp follower.cpp pedestrians.cpp detection.cpp trace.cpp runner.cpp
          metrics.cpp spec_mission.cpp
  DEPS cbfstl::control cbfstl::cbf cbfstl::model Eigen3::Eigen)

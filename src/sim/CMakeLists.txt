cbfstl_add_module(sim
  SOURCES world.cpp follower.cpp pedestrians.cpp crowd_record.cpp detection.cpp trace.cpp runner.cpp
          metrics.cpp chatter.cpp spec_mission.cpp folded_mission.cpp
          clearance.cpp contacts.cpp freezing.cpp guided_user.cpp path_metrics.cpp proxemics.cpp
          user_view.cpp recording_predictor.cpp spec_barrier.cpp
          social_force.cpp social_force_motion.cpp reactive_replay.cpp crowd_models.cpp
  DEPS cbfstl::control cbfstl::cbf cbfstl::stl cbfstl::model Eigen3::Eigen)

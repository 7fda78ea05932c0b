cbfstl_add_module(qp SOURCES problem.cpp result.cpp constraint_set.cpp cone_factor.cpp
                  cone_model.cpp dual_active_set.cpp residuals.cpp solver.cpp DEPS Eigen3::Eigen)

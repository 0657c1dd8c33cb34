# lib/belief: the particle filters and the estimator.
aloft_add_part(belief)
target_link_libraries(aloft_belief PUBLIC Eigen3::Eigen)

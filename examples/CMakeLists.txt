# Small programs a new user copies from.
add_executable(example_reach reach.cpp)
target_link_libraries(example_reach PRIVATE graspling::graspling)
add_executable(example_experiment experiment.cpp)
target_link_libraries(example_experiment PRIVATE graspling::graspling)

# Small programs a new user copies from.
add_executable(example_reach reach.cpp)
target_link_libraries(example_reach PRIVATE graspling::graspling)

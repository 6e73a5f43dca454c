# Google Benchmark programs, one per bench_*.cpp. Raw-engine reference scenes (the same
# bodies stepped directly on each engine, without graspling) live in raw/, with the
# RecordingWorld that captures graspling's scenes for them, and are linked into the
# benchmarks that compare against them.
find_package(benchmark REQUIRED)
find_package(PkgConfig)

add_library(graspling_bench_raw STATIC raw/raw_scene.cpp raw/recording_world.cpp)
target_include_directories(graspling_bench_raw PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspling_bench_raw PUBLIC graspling::core)
if(TARGET graspling_bullet)
  file(GLOB raw_bullet CONFIGURE_DEPENDS raw/bullet_*.cpp)
  target_sources(graspling_bench_raw PRIVATE ${raw_bullet})
  target_link_libraries(graspling_bench_raw PRIVATE PkgConfig::GRASPLING_BULLET)
  target_compile_definitions(graspling_bench_raw PUBLIC GRASPLING_HAVE_BULLET=1)
endif()
if(TARGET graspling_ode)
  file(GLOB raw_ode CONFIGURE_DEPENDS raw/ode_*.cpp)
  target_sources(graspling_bench_raw PRIVATE ${raw_ode})
  target_link_libraries(graspling_bench_raw PRIVATE PkgConfig::GRASPLING_ODE)
  target_compile_definitions(graspling_bench_raw PUBLIC GRASPLING_HAVE_ODE=1)
endif()

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE graspling::graspling graspling_bench_raw benchmark::benchmark)
endforeach()

# The raw padded scene must be graspling's scene (bit-identical steps where the engines allow);
# a benchmark against another scene would measure nothing. A test, not a timing.
if(GRASPLING_BUILD_TESTS)
  add_test(NAME bench_raw_pads_faithful COMMAND bench_physics --check-pads)
endif()

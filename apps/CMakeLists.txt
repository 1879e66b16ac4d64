# The dfslam program: thin subcommands (cmd_*.cpp) over the libraries.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# The evaluation suite's logic (dfslam bench), a library so that its tests link it.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
add_library(dfslam_bench STATIC ${bench_sources})
target_include_directories(dfslam_bench PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dfslam_bench PUBLIC df::core df::io df::eval df::synth yaml-cpp nlohmann_json::nlohmann_json
                      PRIVATE spdlog::spdlog ${OpenCV_LIBS})

add_executable(dfslam main.cpp openmp_spin.cpp run_job.cpp thread_budget.cpp live_view.cpp map_run_folder.cpp ${command_sources})
target_include_directories(dfslam PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(dfslam PRIVATE DFSLAM_GOMP_SPINCOUNT="${DFSLAM_GOMP_SPINCOUNT}")
target_link_libraries(dfslam PRIVATE df::core df::io df::eval df::graph df::track df::synth df::net df::slam df::place df::viz dfslam_bench CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)

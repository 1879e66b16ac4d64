# The dfslam program: thin subcommands (cmd_*.cpp) over the libraries.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(dfslam main.cpp run_job.cpp ${command_sources})
target_include_directories(dfslam PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dfslam PRIVATE df::core df::io df::eval df::graph df::track df::synth df::net df::slam df::place df::viz CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)

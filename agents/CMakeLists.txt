# One thin executable per agent: flags, scenario, the library object, its DDS binding, spin.
function(argus_agent name source)
  add_executable(${name} ${source})
  argus_target_options(${name})
  target_link_libraries(${name} PRIVATE Argus::dds CLI11::CLI11 spdlog::spdlog)
  # Beside argus-launch in bin/: users start agents by hand on other hosts (deploy/multihost),
  # so they belong on the PATH, and argus-launch looks beside itself first.
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

argus_agent(argus-world world/main.cpp)
argus_agent(argus-tracker tracker/main.cpp)
argus_agent(argus-coordinator coordinator/main.cpp)
argus_agent(argus-sensor sensor/main.cpp)
argus_agent(argus-referee referee/main.cpp)
argus_agent(argus-judge judge/main.cpp)
argus_agent(argus-fusion fusion/main.cpp)

// posable: the desktop simulator. See simulator/config.h for the command line.
#include <cstdio>
#include <string>

#include <base/huge_page_heap.h>
#include <simulator/config.h>
#include <simulator/desktop.h>

#include "glfw_loop.h"

int main(int argc, char** argv) {
  posable::restart_with_huge_page_heap(argv);
  posable::simulator::Config config;
  const std::string problem = posable::simulator::parse_command_line(argc, argv, config);
  if (!problem.empty()) {
    const bool help = problem == posable::simulator::usage();
    std::fputs(problem.c_str(), help ? stdout : stderr);
    return help ? 0 : 2;
  }
  if (config.headless) return posable::simulator::run_headless(config);
  return posable::platform::run_desktop(config);
}

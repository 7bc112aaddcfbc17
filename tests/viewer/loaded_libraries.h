#pragma once
// Whether a shared library is mapped into this process (/proc/self/maps): the GL tests check
// which platform libraries a process has loaded.

#include <fstream>
#include <sstream>
#include <string>

namespace mexi::testing {

inline bool Loaded(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  std::stringstream text;
  text << maps.rdbuf();
  return text.str().find(library) != std::string::npos;
}

}  // namespace mexi::testing

#include "rt/machine.h"

#include <sys/utsname.h>

#include <fstream>
#include <thread>

namespace rt {

std::string machine_description() {
  const unsigned threads = std::thread::hardware_concurrency();
  std::string text =
      threads ? std::to_string(threads) + (threads == 1 ? " hardware thread" : " hardware threads")
              : std::string("unknown hardware threads");
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    const std::string key = "model name";
    if (line.compare(0, key.size(), key) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos && colon + 2 <= line.size())
      text += ", " + line.substr(colon + 2);
    break;
  }
  utsname name{};
  if (uname(&name) == 0) text += std::string(", ") + name.sysname + " " + name.release;
  return text;
}

}  // namespace rt

// Code under test. It calls Config::Read, defined in another translation unit.
#include "server_settings.h"

#include <algorithm>

#include "config.h"

ServerSettings LoadServerSettings() {
  ServerSettings s;
  std::string port = Config::Read(kServerConfigPath, "port");
  if (!port.empty()) s.port = std::stoi(port);
  std::string workers = Config::Read(kServerConfigPath, "workers");
  if (!workers.empty()) s.workers = std::clamp(std::stoi(workers), 1, 64);
  s.tls = Config::Read(kServerConfigPath, "tls") == "on";
  return s;
}

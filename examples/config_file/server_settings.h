// Business logic: turns the server's configuration file into settings.
#ifndef EXAMPLES_CONFIG_FILE_SERVER_SETTINGS_H_
#define EXAMPLES_CONFIG_FILE_SERVER_SETTINGS_H_

#include <string>

struct ServerSettings {
  int port = 80;
  int workers = 4;
  bool tls = false;
};

// The file it reads; there is no way to pass another one (legacy code).
inline const char kServerConfigPath[] = "/etc/myserver/server.conf";

// Reads kServerConfigPath with Config::Read. Missing keys keep their
// defaults; `workers` is clamped to [1, 64].
ServerSettings LoadServerSettings();

#endif  // EXAMPLES_CONFIG_FILE_SERVER_SETTINGS_H_

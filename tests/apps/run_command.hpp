#pragma once
// Runs the csf executable as a user would and captures its output and exit status.
#include <fmt/format.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace cli_test {

struct Result {
  int status = -1;
  std::string out;  // stdout, and stderr unless merge_stderr is false
};

inline Result run(const std::string& args, bool merge_stderr = true) {
  const std::string command = fmt::format("env -u CSF_PLUGIN_PATH '{}' {}{}", CSF_EXECUTABLE, args,
                                          merge_stderr ? " 2>&1" : " 2>/dev/null");
  Result r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buffer{};
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) r.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace cli_test

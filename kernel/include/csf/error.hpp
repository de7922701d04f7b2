#pragma once
// Typed errors of the kernel. Every error says what went wrong in one sentence that names the
// thing involved (a file, a component, a parameter); code() lets callers branch without parsing.
#include <stdexcept>
#include <string>

#include "csf/export.hpp"

namespace csf {

enum class ErrorCode {
  plugin_not_a_library,
  plugin_open_failed,
  plugin_no_entry_point,
  plugin_bad_magic,
  plugin_abi_mismatch,
  plugin_compiler_mismatch,
  plugin_bad_descriptor,
  duplicate_component,
  unknown_component,
  parameter_unknown,
  parameter_type,
  parameter_range,
  schedule_missing_provider,
  schedule_duplicate_provider,
  schedule_cycle,
  access_violation,
  representation_mismatch,
  config_syntax,
  config_invalid,
  io,
};

CSF_API const char* to_string(ErrorCode code);

class CSF_API Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace csf

#include "csf/error.hpp"

namespace csf {

const char* to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::plugin_not_a_library:
      return "plugin_not_a_library";
    case ErrorCode::plugin_open_failed:
      return "plugin_open_failed";
    case ErrorCode::plugin_no_entry_point:
      return "plugin_no_entry_point";
    case ErrorCode::plugin_bad_magic:
      return "plugin_bad_magic";
    case ErrorCode::plugin_abi_mismatch:
      return "plugin_abi_mismatch";
    case ErrorCode::plugin_compiler_mismatch:
      return "plugin_compiler_mismatch";
    case ErrorCode::plugin_bad_descriptor:
      return "plugin_bad_descriptor";
    case ErrorCode::duplicate_component:
      return "duplicate_component";
    case ErrorCode::unknown_component:
      return "unknown_component";
    case ErrorCode::parameter_unknown:
      return "parameter_unknown";
    case ErrorCode::parameter_type:
      return "parameter_type";
    case ErrorCode::parameter_range:
      return "parameter_range";
    case ErrorCode::schedule_missing_provider:
      return "schedule_missing_provider";
    case ErrorCode::schedule_duplicate_provider:
      return "schedule_duplicate_provider";
    case ErrorCode::schedule_cycle:
      return "schedule_cycle";
    case ErrorCode::access_violation:
      return "access_violation";
    case ErrorCode::representation_mismatch:
      return "representation_mismatch";
    case ErrorCode::config_syntax:
      return "config_syntax";
    case ErrorCode::config_invalid:
      return "config_invalid";
    case ErrorCode::io:
      return "io";
  }
  return "unknown";
}

}  // namespace csf

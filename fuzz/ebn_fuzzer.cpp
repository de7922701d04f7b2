// libFuzzer target for the network language: parse, check and compile arbitrary text. Any crash,
// sanitizer report, leak or hang is a bug: bad input must only ever produce diagnostics.
#include <csf/dsl/compiler.hpp>
#include <csf/dsl/engine.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Imports resolve against a directory without .ebn files, so inputs stay self-contained.
  static const std::filesystem::path directory = std::filesystem::temp_directory_path() / "csf-fuzz-empty";
  const csf::dsl::CompileResult result = csf::dsl::compile_text(text, "fuzz.ebn", directory);
  for (const auto& d : result.diagnostics.items()) (void)csf::dsl::render(d, {true, true});
  (void)csf::dsl::to_json(result.diagnostics.items());
  if (result.network) {
    // A network that compiled must also run: evaluate and decide on a neutral state.
    std::vector<double> truth(result.network->propositions.size(), 0.5);
    std::vector<double> features(result.network->features.size(), 1.0);
    csf::dsl::evaluate_propositions(*result.network, truth, features);
    csf::dsl::Engine engine(result.network);
    (void)engine.decide(truth);
  }
  return 0;
}

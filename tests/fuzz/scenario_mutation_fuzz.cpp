// Robustness of the scenario loader: mutants of the shipped scenarios (bytes flipped, lines
// deleted, duplicated or swapped, YAML tokens inserted) must never make parse_scenario throw or
// crash, and each must give either a scenario or at least one error located in the file.
// Usage: scenario_mutation_fuzz [ITERATIONS] (default 20000; ALOFT_FUZZ_ITERATIONS overrides).
#include "aloft/core/random.hpp"
#include "aloft/world/scenario_loader.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace {

using aloft::Rng;

// Tokens that stress YAML's structure, its scalars and the loader's number and key handling.
constexpr std::array<std::string_view, 40> kTokens = {
    ":",      ": ",   "- ",    "-",      "[",      "]",        "{",       "}",
    ",",      "&a ",  "*a",    "!!str ", "!!map ", "'",        "\"",      "\n",
    "  ",     "\t",   "#",     "? ",     "|\n",    ">\n",      "~",       "null",
    ".nan",   ".inf", "-.inf", "1e999",  "-1",     "0",        "0x10",    "1e-400",
    "[0, 0]", "[]",   "{}",    "---\n",  "...\n",  "\xff\xfe", "name: x", "agents: []"};

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line + "\n");
  return lines;
}

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line;
  return text;
}

std::size_t pick(Rng& rng, std::size_t n) { return static_cast<std::size_t>(rng.below(n)); }

// One random edit of `text`, in place.
void mutate_once(std::string& text, Rng& rng) {
  if (text.empty()) {
    text = std::string(kTokens[pick(rng, kTokens.size())]);
    return;
  }
  switch (rng.below(7)) {
    case 0:  // flip one bit
      text[pick(rng, text.size())] ^= static_cast<char>(1u << rng.below(8));
      break;
    case 1: {  // delete a short run of bytes
      const std::size_t at = pick(rng, text.size());
      text.erase(at, 1 + pick(rng, 8));
      break;
    }
    case 2: {  // insert a token
      const std::size_t at = pick(rng, text.size() + 1);
      text.insert(at, kTokens[pick(rng, kTokens.size())]);
      break;
    }
    default: {  // line edits: delete, duplicate, swap, or replace with another file line
      auto lines = split_lines(text);
      if (lines.empty()) break;
      const std::size_t i = pick(rng, lines.size());
      const std::size_t j = pick(rng, lines.size());
      switch (rng.below(4)) {
        case 0: lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(i)); break;
        case 1: lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[j]); break;
        case 2: std::swap(lines[i], lines[j]); break;
        default: lines[i] = lines[j]; break;
      }
      text = join(lines);
      break;
    }
  }
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

long iterations_from(int argc, char** argv) {
  if (const char* env = std::getenv("ALOFT_FUZZ_ITERATIONS")) return std::atol(env);
  if (argc > 1) return std::atol(argv[1]);
  return 20000;
}

}  // namespace

int main(int argc, char** argv) {
  const long iterations = iterations_from(argc, argv);
  std::vector<std::string> bases;
  for (const char* name : {"default", "harbour", "crossroads"}) {
    bases.push_back(
        read_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml"));
    if (bases.back().empty()) {
      std::cerr << "cannot read the shipped scenario " << name << ".yaml\n";
      return 1;
    }
  }
  Rng rng(20261213);
  long valid = 0;
  long failures = 0;
  for (long n = 0; n < iterations; ++n) {
    std::string text = bases[pick(rng, bases.size())];
    const std::size_t edits = 1 + pick(rng, 4);
    for (std::size_t e = 0; e < edits; ++e) mutate_once(text, rng);
    const int line_count = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
    try {
      const aloft::ScenarioLoadResult result = aloft::parse_scenario(text, "mutant.yaml");
      bool ok = result.scenario.has_value() != !result.errors.empty();
      for (const auto& error : result.errors)
        ok = ok && error.file == "mutant.yaml" && error.line >= 1 && error.line <= line_count;
      if (result.scenario) ++valid;
      if (!ok) {
        ++failures;
        std::cerr << "mutant " << n << ": no scenario and no located error, or an error outside "
                  << "the file's " << line_count << " lines:\n";
        for (const auto& error : result.errors) std::cerr << "  " << error.to_string() << '\n';
        std::cerr << "---- text ----\n" << text << "\n--------------\n";
      }
    } catch (const std::exception& exception) {
      ++failures;
      std::cerr << "mutant " << n << ": parse_scenario threw: " << exception.what() << '\n'
                << "---- text ----\n"
                << text << "\n--------------\n";
    }
    if (failures >= 5) break;
  }
  std::cout << iterations << " mutants, " << valid << " still valid, " << failures << " failures\n";
  return failures == 0 ? 0 : 1;
}

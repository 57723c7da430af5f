// argus-contract: the wire contract as docs/protocol.md shows it. Prints the topic table
// (common/src/dds/contract.cpp, the table the agents build their endpoints from) as markdown,
// or checks that a document holds it between its contract markers.

#include "argus/dds/contract.hpp"

#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

namespace {

constexpr const char* kBegin = "<!-- contract:begin (argus-contract prints it; do not edit by hand) -->";
constexpr const char* kEnd = "<!-- contract:end -->";

// What the document holds between the markers; throws when they are missing.
std::string table_in(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read it");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const size_t begin = s.find(kBegin), end = s.find(kEnd);
  if (begin == std::string::npos || end == std::string::npos || end < begin)
    throw std::runtime_error(path + ": no contract markers ('" + std::string(kBegin) + "' ... '" + kEnd + "')");
  const size_t from = s.find('\n', begin) + 1;
  return s.substr(from, end - from);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"argus-contract: the wire contract's topic table (topic, type, writers, readers, QoS, why) as markdown.\n"
               "Examples: argus-contract                       # print it\n"
               "          argus-contract --check docs/protocol.md  # exit 1 if the document's table differs\n"
               "Exit status: 0 printed or equal; 1 the document's table differs; 2 bad arguments or no markers."};
  std::string check;
  app.add_option("--check", check, "A markdown file whose table between the contract markers must equal the contract's")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  const std::string table = argus::dds::contract_markdown();
  if (check.empty()) {
    std::cout << kBegin << "\n" << table << kEnd << "\n";
    return 0;
  }
  try {
    if (table_in(check) == table) return 0;
    std::cerr << check << ": its topic table differs from the wire contract; replace the lines between the markers "
              << "with what argus-contract prints:\n" << table;
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "argus-contract: " << e.what() << "\n";
    return 2;
  }
}

#include "cli_errors.hpp"

#include <string_view>

namespace pedgait::cli {

namespace {

bool starts_with(std::string_view s, std::string_view p) {
  return s.substr(0, p.size()) == p;
}

// the text after the first occurrence of `marker`, or empty
std::string after(const std::string& s, const std::string& marker) {
  const auto at = s.find(marker);
  return at == std::string::npos ? std::string() : s.substr(at + marker.size());
}

std::string own_words(const CLI::Error& e) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const std::string args = after(what, "expected: ");
    return "unknown argument" + std::string(args.find(' ') != std::string::npos ? "s" : "") + ": " +
           (args.empty() ? what : args);
  }
  if (dynamic_cast<const CLI::RequiredError*>(&e)) {
    if (starts_with(what, "A subcommand") || starts_with(what, "Requires at least")) {
      return "name a command: run, compare, reproduce, bench-gaits, serve, view, export-mcap or urdf";
    }
    const std::string flag = what.substr(0, what.find(" is required"));
    return flag + ": required";
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    // "runs: At least 2 required but received 1", "--scenario: 1 required TEXT missing",
    // "Expected exactly 2 arguments to runs, got 3"
    const auto colon = what.find(": ");
    const std::string least = after(what, ": At least ");
    if (colon != std::string::npos && !least.empty()) {
      const std::string n = least.substr(0, least.find(' '));
      return what.substr(0, colon) + ": needs at least " + n + " value" + (n == "1" ? "" : "s") +
             ", got " + after(least, "received ");
    }
    const std::string most = after(what, ": At Most ");
    if (colon != std::string::npos && !most.empty()) {
      const std::string n = most.substr(0, most.find(' '));
      return what.substr(0, colon) + ": takes at most " + n + " value" + (n == "1" ? "" : "s") +
             ", got " + after(most, "received ");
    }
    if (colon != std::string::npos) return what.substr(0, colon) + ": needs a value";
    const std::string to = after(what, " arguments to ");
    if (!to.empty()) {
      return to.substr(0, to.find(',')) + ": wrong number of values (" +
             what.substr(0, what.find(" arguments")) + ", got " + after(to, "got ") + ")";
    }
    return what;
  }
  if (dynamic_cast<const CLI::ConversionError*>(&e)) {
    // "Could not convert: --seed = abc"
    const std::string rest = after(what, "Could not convert: ");
    const auto eq = rest.find(" = ");
    if (eq != std::string::npos) {
      return rest.substr(0, eq) + ": '" + rest.substr(eq + 3) + "' is not a valid value";
    }
    return what;
  }
  if (dynamic_cast<const CLI::ValidationError*>(&e)) {
    // a set of names: "--terrain: hilly not in {flat,rough}"
    const auto colon = what.find(": ");
    const auto in = what.find(" not in {");
    if (colon != std::string::npos && in != std::string::npos && in > colon) {
      std::string names = what.substr(in + 9);
      names = names.substr(0, names.find('}'));
      for (auto p = names.find(','); p != std::string::npos; p = names.find(',', p + 2)) {
        names.replace(p, 1, ", ");
      }
      return what.substr(0, colon) + ": '" + what.substr(colon + 2, in - colon - 2) +
             "' is not one of " + names;
    }
  }
  return what;  // the tool's own checks (ValidationError with the flag's name) and the rest
}

}  // namespace

std::string command_line_message(const CLI::Error& e) {
  return "pedgait: " + own_words(e) + " (see --help)\n";
}

}  // namespace pedgait::cli

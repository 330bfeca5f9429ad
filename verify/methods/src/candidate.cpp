// Candidates as specs and methods: names, commands, the catalogue entry.
#include "arcverify/methods/candidate.hpp"

#include <algorithm>
#include <cctype>
#include <memory>

#include "arcverify/methods/catalogue.hpp"

namespace arcverify {
namespace {

constexpr std::size_t max_name_length = 64;

// Specs live as long as the process: the catalogue's run functions refer to them by name.
std::vector<CandidateSpec>& candidates() {
  static std::vector<CandidateSpec> list;
  return list;
}

bool same(const CandidateSpec& a, const CandidateSpec& b) {
  return a.name == b.name && a.command == b.command && a.case_timeout_s == b.case_timeout_s &&
         a.hello_timeout_s == b.hello_timeout_s && a.env == b.env && a.cwd == b.cwd;
}

}  // namespace

void check_candidate_name(const std::string& name) {
  const bool allowed_chars = std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.' || ch == '-';
  });
  if (name.empty() || name.size() > max_name_length || !allowed_chars) {
    throw InvalidInput("candidate name '" + name.substr(0, 80) +
                       "': must be 1 to 64 letters, digits, '_', '.' or '-'");
  }
}

std::vector<std::string> split_command(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;  // the open quote, if any
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (quote == '\'') {  // nothing is special inside single quotes but the closing one
      if (ch == '\'')
        quote = 0;
      else
        word += ch;
    } else if (quote == '"') {  // a backslash escapes only \ " $ ` inside double quotes
      if (ch == '"') {
        quote = 0;
      } else if (ch == '\\' && i + 1 < text.size() &&
                 std::string("\\\"$`").find(text[i + 1]) != std::string::npos) {
        word += text[++i];
      } else {
        word += ch;
      }
    } else if (ch == '\'' || ch == '"') {
      quote = ch;
      in_word = true;
    } else if (ch == '\\' && i + 1 < text.size()) {
      word += text[++i];
      in_word = true;
    } else if (std::isspace(static_cast<unsigned char>(ch))) {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += ch;
      in_word = true;
    }
  }
  if (quote)
    throw InvalidInput("command '" + text + "': unterminated " + std::string(1, quote) + " quote");
  if (in_word) words.push_back(word);
  if (words.empty()) throw InvalidInput("command '" + text + "': empty");
  return words;
}

CandidateSpec parse_candidate_argument(const std::string& argument) {
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos)
    throw InvalidInput("--candidate " + argument + ": must be NAME=COMMAND");
  CandidateSpec spec;
  spec.name = argument.substr(0, eq);
  check_candidate_name(spec.name);
  spec.command = split_command(argument.substr(eq + 1));
  return spec;
}

bool is_candidate(const std::string& method) {
  return find_candidate(method) != nullptr;
}

const CandidateSpec* find_candidate(const std::string& method) {
  for (const auto& c : candidates())
    if (c.name == method) return &c;
  return nullptr;
}

void add_candidate(const CandidateSpec& spec) {
  check_candidate_name(spec.name);
  if (const CandidateSpec* known = find_candidate(spec.name)) {
    if (same(*known, spec)) return;
    throw InvalidInput("candidate '" + spec.name + "' is declared twice, differently");
  }
  if (find_method(spec.name))
    throw InvalidInput("candidate '" + spec.name +
                       "': the name of a built-in method; choose another");
  if (spec.command.empty()) throw InvalidInput("candidate '" + spec.name + "': empty command");
  if (!(spec.case_timeout_s > 0) || !(spec.hello_timeout_s > 0))
    throw InvalidInput("candidate '" + spec.name +
                       "': case_timeout_s and hello_timeout_s must be > 0");
  candidates().push_back(spec);
  const std::string name = spec.name;
  add_method(
      {name,
       "external candidate (DESIGN §8): " + spec.command.front(),
       MethodRole::subject,
       tol::method::closed_form,
       {},
       [name](const Problem& p, const Options&) { return run_candidate(*find_candidate(name), p); },
       {},
       std::nullopt});
}

}  // namespace arcverify

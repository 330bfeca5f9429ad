// Candidates as declared: their names and commands.
#include "arcverify/candidates/candidate_spec.hpp"

#include <cctype>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

void check_candidate_name(const std::string& name) {
  check_user_method_name(name, "candidate");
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

}  // namespace arcverify

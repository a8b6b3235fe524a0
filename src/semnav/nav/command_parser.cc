#include "semnav/nav/command_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>

#include "semnav/nav/class_names.h"

namespace semnav::nav {
namespace {

std::vector<std::string> Tokens(const std::string& normalized) {
  std::vector<std::string> tokens;
  std::istringstream in(normalized);
  for (std::string t; in >> t;) tokens.push_back(t);
  return tokens;
}

bool IsNumber(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// The first class named in tokens[begin, end): longest phrase (up to three words) first.
std::optional<std::string> FindClass(const std::vector<std::string>& tokens, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    for (std::size_t n = std::min<std::size_t>(3, end - i); n >= 1; --n) {
      std::string phrase = tokens[i];
      for (std::size_t k = 1; k < n; ++k) phrase += " " + tokens[i + k];
      if (auto name = CanonicalClassName(phrase)) return name;
    }
  }
  return std::nullopt;
}

// Finds "room N" / "room number N" with the words that tie it to an object ("in the room N"),
// erases them from `tokens` and returns N (empty when absent).
std::string ExtractRoom(std::vector<std::string>& tokens) {
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i] != "room" && tokens[i] != "office") continue;
    std::size_t j = i + 1;
    if (j < tokens.size() && tokens[j] == "number") ++j;
    if (j >= tokens.size() || !IsNumber(tokens[j])) continue;
    std::string number = tokens[j];
    std::size_t first = i;
    if (first > 0 && (tokens[first - 1] == "the" || tokens[first - 1] == "a")) --first;
    if (first > 0 && (tokens[first - 1] == "in" || tokens[first - 1] == "inside" || tokens[first - 1] == "of")) --first;
    tokens.erase(tokens.begin() + static_cast<std::ptrdiff_t>(first),
                 tokens.begin() + static_cast<std::ptrdiff_t>(j + 1));
    return number;
  }
  return {};
}

}  // namespace

std::string ParsedCommand::Describe() const {
  if (kind == Kind::kRoom) return "room " + room;
  std::string s = class_name;
  if (!support_class.empty()) s += " on " + support_class;
  if (!room.empty()) s += " in room " + room;
  return s;
}

Result<ParsedCommand> ParseCommand(const std::string& text) {
  ParsedCommand command;
  command.text = text;
  std::vector<std::string> tokens = Tokens(NormalizeText(text));
  if (tokens.empty()) return MakeError(ErrorCode::kInvalidArgument, "the command is empty").WithField("command");
  const std::string room = ExtractRoom(tokens);
  for (const std::string& t : tokens) command.nearest |= (t == "nearest" || t == "closest");
  // "on" / "on top of" splits the object from its support.
  std::size_t on = tokens.size();
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i] == "on" || tokens[i] == "onto" || tokens[i] == "upon") {
      on = i;
      break;
    }
  }
  const std::optional<std::string> object = FindClass(tokens, 0, on);
  if (on < tokens.size()) {
    const std::optional<std::string> support = FindClass(tokens, on + 1, tokens.size());
    if (!support) {
      return MakeError(ErrorCode::kNotFound, fmt::format("'{}': no known object after 'on'", text))
          .WithField("command");
    }
    command.support_class = *support;
  }
  if (object) {
    command.class_name = *object;
    command.room = room;
  } else if (!room.empty() && command.support_class.empty()) {
    command.kind = ParsedCommand::Kind::kRoom;
    command.room = room;
  } else {
    return MakeError(
               ErrorCode::kNotFound,
               fmt::format("'{}' names no known object or room (e.g. \"find a bottle\", \"go to room 805\")", text))
        .WithField("command");
  }
  return command;
}

}  // namespace semnav::nav

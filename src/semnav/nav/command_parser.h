#pragma once

// Plain-English navigation commands -> what to look for:
//   "find a bottle", "go to the chair", "bring me a cup"    -> object of a class
//   "the nearest chair"                                      -> the same, nearest made explicit
//   "the cup on the table"                                   -> object + support relation
//   "the chair in room 803"                                  -> object + room relation
//   "go to room 805"                                         -> a room (its door plate)
// Verbs, articles and politeness are ignored; class names go through class_names.h (synonyms,
// plurals, VOC spellings).

#include <string>
#include <vector>

#include "semnav/core/error.h"

namespace semnav::nav {

struct ParsedCommand {
  enum class Kind { kObject, kRoom };
  std::string text;                 // as given
  Kind kind = Kind::kObject;
  std::string class_name;           // kObject: the COCO class
  std::string room;                 // kRoom: the room; kObject: "in room N" (empty: no relation)
  std::string support_class;        // kObject: "on the X" (empty: no relation)
  bool nearest = false;             // "nearest" / "closest" said explicitly

  // "chair in room 803", "room 805", "cup on dining table".
  std::string Describe() const;
};

// kNotFound when the text names no known object and no room, kInvalidArgument when it is empty or
// names a relation without its object ("the cup on the").
Result<ParsedCommand> ParseCommand(const std::string& text);

}  // namespace semnav::nav

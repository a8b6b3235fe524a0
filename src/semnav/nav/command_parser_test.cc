#include "semnav/nav/command_parser.h"

#include <gtest/gtest.h>

#include "semnav/nav/class_names.h"

namespace semnav::nav {
namespace {

ParsedCommand Parse(const std::string& text) {
  auto parsed = ParseCommand(text);
  EXPECT_TRUE(parsed.ok()) << text << ": " << (parsed.ok() ? "" : parsed.error().ToString());
  return parsed.ok() ? *parsed : ParsedCommand{};
}

TEST(ClassNames, SynonymsMapToCoco) {
  for (const char* tv : {"tv", "monitor", "television", "tvmonitor", "tv monitor", "tvs", "monitors"}) {
    EXPECT_EQ(CanonicalClassName(tv), "tv") << tv;
  }
  EXPECT_EQ(CanonicalClassName("sofa"), "couch");
  EXPECT_EQ(CanonicalClassName("couches"), "couch");
  EXPECT_EQ(CanonicalClassName("diningtable"), "dining table");
  EXPECT_EQ(CanonicalClassName("table"), "dining table");
  EXPECT_EQ(CanonicalClassName("dining tables"), "dining table");
  EXPECT_EQ(CanonicalClassName("pottedplant"), "potted plant");
  EXPECT_EQ(CanonicalClassName("plant"), "potted plant");
  EXPECT_EQ(CanonicalClassName("fridge"), "refrigerator");
  EXPECT_EQ(CanonicalClassName("bottles"), "bottle");
  EXPECT_EQ(CanonicalClassName("unicorn"), std::nullopt);
  EXPECT_EQ(CocoClassNames().size(), 80u);
  for (const std::string& name : CocoClassNames()) EXPECT_EQ(CanonicalClassName(name), name);
}

TEST(ClassNames, PluralsReadAsEnglishAndParseBack) {
  EXPECT_EQ(PluralOf("chair"), "chairs");
  EXPECT_EQ(PluralOf("couch"), "couches");
  EXPECT_EQ(PluralOf("bus"), "buses");
  EXPECT_EQ(PluralOf("wine glass"), "wine glasses");
  EXPECT_EQ(PluralOf("bench"), "benches");
  EXPECT_EQ(PluralOf("dining table"), "dining tables");
  EXPECT_EQ(PluralOf("person"), "people");
  EXPECT_EQ(PluralOf("knife"), "knives");
  EXPECT_EQ(PluralOf("scissors"), "scissors");
  // Every regular plural a message prints is understood again in a command.
  for (const std::string& name : CocoClassNames()) {
    EXPECT_EQ(CanonicalClassName(PluralOf(name)), name) << PluralOf(name);
  }
}

TEST(CommandParser, ObjectCommands) {
  for (const char* text : {"find a bottle", "Find a bottle!", "please go to the bottle", "bring me a bottle"}) {
    const ParsedCommand c = Parse(text);
    EXPECT_EQ(c.kind, ParsedCommand::Kind::kObject);
    EXPECT_EQ(c.class_name, "bottle") << text;
    EXPECT_TRUE(c.room.empty());
    EXPECT_TRUE(c.support_class.empty());
  }
  EXPECT_EQ(Parse("go to the chair").class_name, "chair");
  EXPECT_EQ(Parse("bring me a cup").class_name, "cup");
  EXPECT_EQ(Parse("go to the television").class_name, "tv");
  EXPECT_EQ(Parse("find the sofa").class_name, "couch");
  EXPECT_EQ(Parse("go to the potted plant").class_name, "potted plant");
  const ParsedCommand nearest = Parse("the nearest chair");
  EXPECT_EQ(nearest.class_name, "chair");
  EXPECT_TRUE(nearest.nearest);
}

TEST(CommandParser, Relations) {
  const ParsedCommand on = Parse("the cup on the table");
  EXPECT_EQ(on.class_name, "cup");
  EXPECT_EQ(on.support_class, "dining table");
  EXPECT_EQ(on.Describe(), "cup on dining table");
  const ParsedCommand in = Parse("the chair in room 803");
  EXPECT_EQ(in.kind, ParsedCommand::Kind::kObject);
  EXPECT_EQ(in.class_name, "chair");
  EXPECT_EQ(in.room, "803");
  EXPECT_EQ(Parse("bring me the bottle on the dining table in room 804").Describe(),
            "bottle on dining table in room 804");
}

TEST(CommandParser, Rooms) {
  for (const char* text : {"go to room 805", "Room 805", "take me to room number 805."}) {
    const ParsedCommand c = Parse(text);
    EXPECT_EQ(c.kind, ParsedCommand::Kind::kRoom) << text;
    EXPECT_EQ(c.room, "805");
    EXPECT_EQ(c.Describe(), "room 805");
  }
}

TEST(CommandParser, ClearErrors) {
  const auto unknown = ParseCommand("find a unicorn");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kNotFound);
  EXPECT_NE(unknown.error().message.find("'find a unicorn' names no known object or room"), std::string::npos);
  EXPECT_EQ(ParseCommand("  ").error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(ParseCommand("the cup on the moon").error().message.find("no known object after 'on'"), std::string::npos);
  EXPECT_FALSE(ParseCommand("go to room").ok());  // no number: neither object nor room
}

}  // namespace
}  // namespace semnav::nav

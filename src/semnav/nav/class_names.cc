#include "semnav/nav/class_names.h"

#include <cctype>
#include <map>

#include "semnav/core/coco_classes.h"

namespace semnav::nav {
namespace {

// Synonyms and the darknet/VOC spellings of COCO classes. Each value is an official COCO name.
const std::map<std::string, std::string, std::less<>>& Synonyms() {
  static const std::map<std::string, std::string, std::less<>> synonyms = {
      {"tvmonitor", "tv"}, {"tv monitor", "tv"}, {"monitor", "tv"}, {"television", "tv"},
      {"television set", "tv"}, {"screen", "tv"}, {"display", "tv"},
      {"sofa", "couch"}, {"settee", "couch"},
      {"diningtable", "dining table"}, {"table", "dining table"}, {"desk", "dining table"},
      {"pottedplant", "potted plant"}, {"plant", "potted plant"}, {"houseplant", "potted plant"},
      {"flower pot", "potted plant"}, {"flowerpot", "potted plant"},
      {"fridge", "refrigerator"}, {"mug", "cup"}, {"coffee cup", "cup"}, {"glass", "wine glass"},
      {"cellphone", "cell phone"}, {"phone", "cell phone"}, {"mobile phone", "cell phone"},
      {"smartphone", "cell phone"}, {"laptop computer", "laptop"}, {"notebook computer", "laptop"},
      {"computer mouse", "mouse"}, {"remote control", "remote"}, {"hair dryer", "hair drier"},
      {"hairdryer", "hair drier"}, {"doughnut", "donut"}, {"teddy", "teddy bear"},
      {"motorbike", "motorcycle"}, {"aeroplane", "airplane"}, {"plane", "airplane"}, {"bike", "bicycle"},
      {"people", "person"}, {"man", "person"}, {"woman", "person"}, {"someone", "person"},
      {"washbasin", "sink"}, {"basin", "sink"}, {"wc", "toilet"}, {"loo", "toilet"},
      {"stool", "chair"}, {"armchair", "chair"}, {"ball", "sports ball"}, {"bag", "handbag"},
      {"microwave oven", "microwave"}, {"flower vase", "vase"}, {"water bottle", "bottle"},
  };
  return synonyms;
}

// COCO names whose plural is not name + "s" / "es" (or that are plural already).
const std::map<std::string, std::string, std::less<>>& IrregularPlurals() {
  static const std::map<std::string, std::string, std::less<>> plurals = {
      {"person", "people"}, {"mouse", "mice"}, {"knife", "knives"}, {"sheep", "sheep"}, {"skis", "skis"},
      {"scissors", "scissors"}};
  return plurals;
}

bool IsCoco(std::string_view name) {
  for (const std::string& c : CocoClassNames()) {
    if (c == name) return true;
  }
  return false;
}

std::optional<std::string> Lookup(std::string_view phrase) {
  if (IsCoco(phrase)) return std::string(phrase);
  const auto& synonyms = Synonyms();
  if (const auto it = synonyms.find(phrase); it != synonyms.end()) return it->second;
  return std::nullopt;
}

}  // namespace

const std::vector<std::string>& CocoClassNames() {
  static const std::vector<std::string> names(::semnav::CocoClassNames().begin(), ::semnav::CocoClassNames().end());
  return names;
}

std::optional<std::string> CanonicalClassName(std::string_view phrase) {
  if (phrase.empty()) return std::nullopt;
  if (auto name = Lookup(phrase)) return name;
  for (const auto& [singular, plural] : IrregularPlurals()) {
    if (phrase == plural) return singular;
  }
  // Plurals: "chairs", "couches", "tvs"; only the last word is inflected ("dining tables").
  for (std::string_view suffix : {"es", "s"}) {
    if (phrase.size() > suffix.size() + 1 && phrase.ends_with(suffix)) {
      if (auto name = Lookup(phrase.substr(0, phrase.size() - suffix.size()))) return name;
    }
  }
  return std::nullopt;
}

std::string PluralOf(std::string_view class_name) {
  const auto& irregular = IrregularPlurals();
  if (const auto it = irregular.find(class_name); it != irregular.end()) return it->second;
  std::string plural(class_name);
  const bool sibilant = plural.ends_with("s") || plural.ends_with("x") || plural.ends_with("ch") ||
                        plural.ends_with("sh");
  plural += sibilant ? "es" : "s";
  return plural;
}

std::string NormalizeText(std::string_view text) {
  std::string out;
  bool space = false;
  for (const char raw : text) {
    const unsigned char ch = static_cast<unsigned char>(raw);
    if (std::isalnum(ch)) {
      if (space && !out.empty()) out.push_back(' ');
      out.push_back(static_cast<char>(std::tolower(ch)));
      space = false;
    } else {
      space = true;
    }
  }
  return out;
}

}  // namespace semnav::nav

#pragma once

// Object names in plain English -> official COCO-2017 class names ("tv", "couch", "dining table",
// "potted plant" ...), so "find the television", "go to the sofa" and a darknet/VOC label such as
// "tvmonitor" or "diningtable" all name the class the detector and the object map use.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace semnav::nav {

// The 80 COCO-2017 class names, in the detector's index order.
const std::vector<std::string>& CocoClassNames();

// The COCO name for a (lower-case, single-spaced) phrase: a COCO name itself, a synonym or a plural
// ("chairs", "cups", "tvs"). nullopt when the phrase names no class.
std::optional<std::string> CanonicalClassName(std::string_view phrase);

// The English plural of a class name for messages: "chairs", "couches", "wine glasses", "knives",
// "people"; names that are already plural or invariable ("skis", "scissors", "sheep") unchanged.
std::string PluralOf(std::string_view class_name);

// Lower case, every run of characters other than letters and digits replaced by one space, trimmed.
std::string NormalizeText(std::string_view text);

}  // namespace semnav::nav

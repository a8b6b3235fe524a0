#pragma once

// The 80 COCO classes in the contiguous order every COCO model (and ../shared/images/labels) uses,
// spelled as the official COCO annotations spell them ("tv", "couch", "dining table" ...), plus the
// old darknet/VOC spellings that names files still carry ("tvmonitor", "sofa" ...). Shared by
// perception (model names files), the simulator (world files) and navigation (command words).

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace semnav {

// The official names, index = COCO-80 contiguous id (0 = person ... 79 = toothbrush).
std::span<const std::string_view> CocoClassNames();

// The official spelling of `name`: the name itself if it is official, the COCO name for one of the
// six darknet / VOC spellings (sofa, tvmonitor, diningtable, pottedplant, motorbike, aeroplane),
// otherwise `name` unchanged. Leading/trailing spaces are ignored.
std::string CanonicalClassName(std::string_view name);

// The COCO-80 id of an official (or old-spelling) name; nullopt for a non-COCO class.
std::optional<int> CocoClassId(std::string_view name);

// The COCO-80 id of an officially spelled name only ("tv", not "tvmonitor"): for files semnav
// writes itself (world files), where an old spelling is a mistake to report, not to forgive.
std::optional<int> OfficialCocoClassId(std::string_view name);

}  // namespace semnav

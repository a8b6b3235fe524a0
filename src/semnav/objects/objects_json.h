#pragma once

// objects.json read / write (schema in mapped_object.h). Reading checks every field and names the bad
// one: "objects.json: objects[2].position: expected an array of 3 numbers". Unknown keys are errors
// too (a typo must not silently drop data).

#include <filesystem>
#include <string>

#include "semnav/core/error.h"
#include "semnav/objects/mapped_object.h"

namespace semnav::objects {

inline constexpr int kObjectsSchemaVersion = 1;

// Parses objects.json text; `source` names the file in errors.
Result<ObjectMapFile> ParseObjectsJson(const std::string& text, const std::string& source);
Result<ObjectMapFile> ReadObjectsJson(const std::filesystem::path& path);

std::string ObjectsToJson(const ObjectMapFile& file);
// Atomic (core/atomic_file.h).
Status WriteObjectsJson(const std::filesystem::path& path, const ObjectMapFile& file);

}  // namespace semnav::objects

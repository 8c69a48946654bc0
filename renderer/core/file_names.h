#pragma once
// Output names as users type them: the extension matched without regard to case ("X.EXR" is an EXR)
// and a name that is only an extension ("DIR/.png") taken as a PNG called ".png".

#include <filesystem>
#include <string>

namespace lookbench {

// The extension of the file name, lower-cased, with its dot: ".png" for "a/b.PNG" and for "a/.png"
// (a leading-dot name counts as its own extension); "" for "a/b" and "a/b.".
std::string lowerExtension(const std::filesystem::path& path);

// The file name without lowerExtension()'s part, in its original case ("" for "a/.png").
std::string nameWithoutExtension(const std::filesystem::path& path);

} // namespace lookbench

#pragma once
// The formats proctex only reads (JPEG, TIFF), through OpenImageIO, which is loaded the first
// time one is read: OpenImageIO and the libraries Debian builds it with take 0.36 s to load, so
// the program does not link it (see png.h). It lives in a module, libproctex_image_oiio.so,
// looked for in the companion places (base/companion_files.h).
#include <filesystem>

#include "proctex/image/image.h"

namespace proctex::image::detail {

// 8- and 16-bit data scaled to [0, 1]; alpha as stored. UserError, starting with the path, when
// the file cannot be read or the module cannot be loaded.
Image read_with_oiio(const std::filesystem::path& path);

// The module's one entry point (C linkage, so that dlsym finds it by name): reads `path` into
// `image`; on failure returns false with a one-line message in `error` (NUL-terminated).
using OiioReadFunction = bool (*)(const char* path, Image* image, char* error,
                                  std::size_t error_size);
inline constexpr const char* kOiioReadSymbol = "proctex_oiio_read";

}  // namespace proctex::image::detail

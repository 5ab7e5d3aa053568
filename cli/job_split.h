#pragma once
// Splitting one job into tasks that other machines run (docs/cluster.md): `--task I/N` takes
// the I-th of N slices of a turntable's frames, `--tile I/N` the I-th of N bands of rows of one
// image, written as an EXR part that `proctex merge` joins. The split depends only on I, N and
// the job, so every task, and the merge, agree on it without talking.
#include <string>

namespace proctex::cli {

struct TaskIndex {
  int index = 0, count = 1;  // I and N, 0 <= I < N
};

// "I/N". UserError naming `option` for anything else.
TaskIndex parse_task_index(const std::string& option, const std::string& text);

// Frames [first, last) split into count contiguous slices, the earlier ones no larger: slice
// `index` is [first + index * len / count, first + (index + 1) * len / count).
struct FrameSlice {
  int first = 0, last = 0;
};
FrameSlice frame_slice(int first, int last, const TaskIndex& task);

// The rows of band `index` of an image `height` rows high cut into `count` bands at multiples of
// kBandRows (the renderer's tile rows, and even, as baking's pixel quads need): band i starts at
// kBandRows * floor(i * B / count) of the B = ceil(height / kBandRows) blocks. UserError when
// the image has fewer blocks than bands.
inline constexpr int kBandRows = 32;
struct RowBand {
  int first = 0, count = 0;
};
RowBand row_band(int height, const TaskIndex& tile);

}  // namespace proctex::cli

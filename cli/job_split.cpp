#include "cli/job_split.h"

#include <cstdint>

#include "proctex/base/error.h"

namespace proctex::cli {

TaskIndex parse_task_index(const std::string& option, const std::string& text) {
  const auto slash = text.find('/');
  const auto whole_number = [](const std::string& s) {
    return !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (slash == std::string::npos || !whole_number(text.substr(0, slash)) || !whole_number(text.substr(slash + 1)))
    throw UserError(option + " '" + text + "': expected I/N, the I-th of N (counted from 0), e.g. 3/16");
  TaskIndex task{std::stoi(text.substr(0, slash)), std::stoi(text.substr(slash + 1))};
  if (task.count < 1 || task.index >= task.count)
    throw UserError(option + " '" + text + "': expected 0 <= I < N");
  return task;
}

FrameSlice frame_slice(int first, int last, const TaskIndex& task) {
  const std::int64_t frames = last - first;
  return {first + static_cast<int>(frames * task.index / task.count),
          first + static_cast<int>(frames * (task.index + 1) / task.count)};
}

RowBand row_band(int height, const TaskIndex& tile) {
  const std::int64_t blocks = (height + kBandRows - 1) / kBandRows;
  if (tile.count > blocks)
    throw UserError("--tile " + std::to_string(tile.index) + "/" + std::to_string(tile.count) + ": an image " +
                    std::to_string(height) + " rows high has " + std::to_string(blocks) + " bands of " +
                    std::to_string(kBandRows) + " rows at most; give N <= " + std::to_string(blocks));
  const auto start = [&](std::int64_t i) {
    return static_cast<int>(std::min<std::int64_t>(height, kBandRows * (i * blocks / tile.count)));
  };
  return {start(tile.index), start(tile.index + 1) - start(tile.index)};
}

}  // namespace proctex::cli

#pragma once
// Per-thread scratch for the solvers, kept between passes: a pass's tasks take a workspace (made
// the first time by `make`) and give it back, so buffers and reaction objects are built once per
// thread rather than once per pass.
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace proctex::rd::detail {

template <class Workspace>
class WorkspacePool {
 public:
  template <class Make>
  std::unique_ptr<Workspace> acquire(Make&& make) {
    {
      std::lock_guard lock(mutex_);
      if (!pool_.empty()) {
        auto ws = std::move(pool_.back());
        pool_.pop_back();
        return ws;
      }
    }
    return make();
  }
  void release(std::unique_ptr<Workspace> ws) {
    std::lock_guard lock(mutex_);
    pool_.push_back(std::move(ws));
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<Workspace>> pool_;
};

}  // namespace proctex::rd::detail

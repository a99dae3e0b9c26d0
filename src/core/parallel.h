// parallelFor: splits [0, count) into one contiguous range per hardware thread. Used for the
// per-frame host work that scales with the light count (animation, packing, CPU culling); small
// counts run inline, where starting threads would cost more than the work.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace unilight::core {

template <typename Fn>  // fn(begin, end)
void parallelFor(size_t count, size_t minPerThread, Fn&& fn) {
  size_t threads = std::max<size_t>(1, std::thread::hardware_concurrency());
  threads = std::min(threads, std::max<size_t>(1, count / std::max<size_t>(1, minPerThread)));
  if (threads <= 1) {
    fn(size_t(0), count);
    return;
  }
  std::vector<std::thread> pool;
  size_t per = (count + threads - 1) / threads;
  for (size_t t = 1; t < threads; ++t) {
    size_t b = std::min(count, t * per), e = std::min(count, b + per);
    if (b < e) pool.emplace_back([&fn, b, e] { fn(b, e); });
  }
  fn(size_t(0), std::min(count, per));
  for (auto& th : pool) th.join();
}

}  // namespace unilight::core

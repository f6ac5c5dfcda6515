#pragma once
// An uninitialised array of doubles for per-worker outcomes (one value per worker, written once by
// the parallel loop at the worker's index, then read by the selection passes).
//
// Two costs of a plain std::vector<double>(n) dominate a population run of millions of workers on a
// virtual machine: the serial zero-fill, and one page fault per 4 KiB page on first touch (measured
// ~5 µs each here, 12 000 of them for 1e6 workers × 2 joints × 3 outcomes). The buffer is therefore
// left uninitialised and, on Linux, aligned to 2 MiB and advised for transparent huge pages
// (madvise(MADV_HUGEPAGE); the kernel's "madvise" THP mode honours it), so first touch costs one
// fault per 2 MiB. Elsewhere, or if the advice is refused, it is an ordinary aligned allocation.
#include <cstddef>
#include <span>

namespace ergopop::engine {

class OutcomeBuffer {
 public:
  // Throws std::bad_alloc if the memory cannot be had.
  explicit OutcomeBuffer(std::size_t size);
  OutcomeBuffer(const OutcomeBuffer&) = delete;
  OutcomeBuffer& operator=(const OutcomeBuffer&) = delete;
  OutcomeBuffer(OutcomeBuffer&& other) noexcept;  // leaves `other` empty (size 0)
  OutcomeBuffer& operator=(OutcomeBuffer&& other) noexcept;
  ~OutcomeBuffer();

  // Element i is indeterminate until written.
  double& operator[](std::size_t i) noexcept { return data_[i]; }
  [[nodiscard]] std::span<const double> values() const noexcept { return {data_, size_}; }
  // For selections that reorder the values in place.
  [[nodiscard]] std::span<double> values() noexcept { return {data_, size_}; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }

 private:
  double* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace ergopop::engine

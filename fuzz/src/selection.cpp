// The selections' memory (selection.hpp): huge-page blocks cut in order, unmapped when empty.
#include "selection.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <new>

namespace isect::fuzz {
namespace {

std::size_t round_up(std::size_t n, std::size_t to) { return (n + to - 1) / to * to; }
constexpr std::size_t kPage = 4096;

// A mapping of `bytes` (a multiple of kPage) aligned to `align` (a multiple of kPage), advised
// as huge pages (a hint: without transparent huge pages it is plain memory).
char* map_aligned(std::size_t bytes, std::size_t align) {
  const std::size_t span = bytes + align - kPage;
  void* raw = ::mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  char* const r = static_cast<char*>(raw);
  char* const p = reinterpret_cast<char*>(round_up(reinterpret_cast<std::uintptr_t>(r), align));
  if (p > r) ::munmap(r, std::size_t(p - r));
  if (r + span > p + bytes) ::munmap(p + bytes, std::size_t(r + span - (p + bytes)));
  ::madvise(p, bytes, MADV_HUGEPAGE);
  return p;
}

}  // namespace

SelectionArena& SelectionArena::get() {
  static SelectionArena a;
  return a;
}

void* SelectionArena::allocate(std::size_t bytes) {
  bytes = round_up(bytes == 0 ? 1 : bytes, 64);  // cache lines: no two buffers share one
  std::lock_guard<std::mutex> lock(mu_);
  if (bytes > kBlock / 4) {
    const std::size_t n = round_up(bytes, kPage);
    char* p = map_aligned(n, n >= kBlock ? kBlock : kPage);
    own_ += n;
    return p;
  }
  if (!cur_ || used_ + bytes > kBlock) {
    blocks_.reserve(blocks_.size() + 1);  // before the mapping: nothing to undo if this throws
    cur_ = map_aligned(kBlock, kBlock);
    blocks_.push_back({cur_, 0});
    used_ = 0;
  }
  char* p = cur_ + used_;
  used_ += bytes;
  blocks_.back().live += bytes;
  return p;
}

void SelectionArena::deallocate(void* ptr, std::size_t bytes) {
  if (!ptr) return;
  char* const p = static_cast<char*>(ptr);
  bytes = round_up(bytes == 0 ? 1 : bytes, 64);
  std::lock_guard<std::mutex> lock(mu_);
  if (bytes > kBlock / 4) {
    const std::size_t n = round_up(bytes, kPage);
    ::munmap(p, n);
    own_ -= n;
    return;
  }
  char* const base = reinterpret_cast<char*>(reinterpret_cast<std::uintptr_t>(p) & ~(std::uintptr_t(kBlock) - 1));
  for (std::size_t i = 0; i < blocks_.size(); ++i) {
    if (blocks_[i].base != base) continue;
    if ((blocks_[i].live -= bytes) == 0) {
      ::munmap(base, kBlock);
      if (base == cur_) cur_ = nullptr;
      blocks_.erase(blocks_.begin() + std::ptrdiff_t(i));
    }
    return;
  }
}

std::size_t SelectionArena::mapped_bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return blocks_.size() * kBlock + own_;
}

SelectionArena::~SelectionArena() {
  for (const Block& b : blocks_) ::munmap(b.base, kBlock);
}

}  // namespace isect::fuzz

// The campaign runner: workers claim chunks of case indices, generate each case from (seed, index,
// family), ask the oracle once per (ray, shape), run every chosen method in both precisions and
// count. Statistics are per-thread fixed-size arrays merged at the end (no per-case growth);
// findings that could still be selected are kept per thread and offered to the run's bounded
// selections at every chunk end (written at the end), or with --all-findings go to per-thread
// buffers flushed to the shared files at every chunk end.
// Workers stop only between chunks, so an interrupted run has done exactly the chunk slots
// 0..slots_done-1 of its shard and can be resumed from there. Merging and resuming read findings
// files back through one checker (every row's case regenerated and compared).
#include "isect/fuzz/campaign.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <exception>

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <new>
#include <set>
#include <stdexcept>
#include <thread>
#include <type_traits>

#include "lane_twins.hpp"
#include "selection.hpp"
#include "isect/box_slab_rcp.hpp"
#include "isect/casefile.hpp"
#include "isect/files.hpp"
#include "isect/fp.hpp"
#include "isect/fuzz/generators.hpp"
#include "isect/fuzz/rng.hpp"
#include "isect/hexfloat.hpp"
#include "isect/numbers.hpp"
#include "isect/oracle.hpp"
#include "isect/verdict.hpp"

#ifndef ISECT_VERSION
#define ISECT_VERSION "0.1.0"
#endif

namespace isect::fuzz {

std::atomic<bool> shares_busy{false};

namespace {

namespace fs = std::filesystem;
using oracle::Answer;
using oracle::Class;
using oracle::GroupVerdict;
using oracle::Verdict;
using oracle::group_verdict;
using oracle::verdict;

// ---- per-primitive glue: the typed registry functions, called directly ----------------------
template <class T> Ray<double> widen(const Ray<T>& r) {
  return {vec3<double>(r.o), vec3<double>(r.d), double(r.tmin), double(r.tmax)};
}
vec3<double> W(const vec3<float>& v) { return vec3<double>(v); }

struct Outcome { bool hit; double t; };
constexpr int kClassCount = int(Class::invalid) + 1;  // oracle::Class's values are 0..kClassCount-1

// Per-ray work a primitive's rows share: a glue's Prep is computed once per case (prepare) and
// handed to the rows with a prepared twin (prepared_row(m) >= 0), which answer bit for bit as the
// registry function would. Primitives without such rows use NoPrep.
struct NoPrep {};

struct TriangleGlue {
  static constexpr Primitive kP = Primitive::triangle;
  using Case = TriangleCase;
  using Method = TriangleMethod;
  static MethodList<Method> methods() { return triangle_methods(); }
  using Shape = Triangle<float>;  // a member's, for the lanes
  static LanesFn<Shape> lanes_f32(const Method& m) { return triangle_lanes_f32(m.info.name); }
  static LanesFn64<Shape> lanes_f64(const Method& m) { return triangle_lanes_f64(m.info.name); }
  static const Shape& member(const Case& c, int j) { return c.tri[j]; }
  using Prep = NoPrep;
  static Prep prepare(const Case&, const Ray<double>&) { return {}; }
  static int prepared_row(const Method&) { return -1; }
  static int count(const Case& c) { return c.count; }
  static Answer ask(const Case& c, int j) { return oracle::triangle(c.ray, c.tri[j], oracle::kT32); }
  static Outcome f32(const Method& m, int, const Prep&, const Case& c, int j) {
    const auto h = m.f32(c.ray, c.tri[j]);
    return {h.hit, double(h.t)};
  }
  using Shape64 = Triangle<double>;  // member j widened once for every double method
  static Shape64 wide(const Case& c, int j) { return {W(c.tri[j].a), W(c.tri[j].b), W(c.tri[j].c)}; }
  static Outcome f64(const Method& m, int, const Prep&, const Shape64& s, const Ray<double>& r) {
    const auto h = m.f64(r, s);
    return {h.hit, h.t};
  }
  static int shape(const Case& c, int j, float* s) {
    const float v[9] = {c.tri[j].a.x, c.tri[j].a.y, c.tri[j].a.z, c.tri[j].b.x, c.tri[j].b.y,
                        c.tri[j].b.z, c.tri[j].c.x, c.tri[j].c.y, c.tri[j].c.z};
    std::copy(v, v + 9, s);
    return 9;
  }
};

struct BoxGlue {
  static constexpr Primitive kP = Primitive::box;
  using Case = BoxCase;
  using Method = BoxMethod;
  using Shape = Box<float>;
  static LanesFn<Shape> lanes_f32(const Method& m) { return box_lanes_f32(m.info.name); }
  static LanesFn64<Shape> lanes_f64(const Method&) { return nullptr; }
  static const Shape& member(const Case& c, int) { return c.box; }
  static MethodList<Method> methods() { return box_methods(); }
  // The BVH node-test rows (slab_robust_rcp*) share the ray's reciprocals (box::rcp_ray: three
  // divisions, in long double for double rays), computed once per case and precision.
  struct Prep { box::RcpRay<float> q32; box::RcpRay<double> q64; };
  static Prep prepare(const Case& c, const Ray<double>& r64) { return {box::rcp_ray(c.ray), box::rcp_ray(r64)}; }
  static int prepared_row(const Method& m) {
    for (box::RcpForm f : {box::RcpForm::narrow, box::RcpForm::folded, box::RcpForm::widening})
      if (std::string_view(m.info.name) == box::rcp_form_name(f)) return int(f);
    return -1;
  }
  static int count(const Case&) { return 1; }
  static Answer ask(const Case& c, int) { return oracle::box(c.ray, c.box, oracle::kT32); }
  static Outcome f32(const Method& m, int row, const Prep& q, const Case& c, int) {
    const auto h = row >= 0 ? box::slab_robust_rcp_form(c.ray, q.q32, c.box, box::RcpForm(row)) : m.f32(c.ray, c.box);
    return {h.hit, double(h.t)};
  }
  using Shape64 = Box<double>;
  static Shape64 wide(const Case& c, int) { return {W(c.box.lo), W(c.box.hi)}; }
  static Outcome f64(const Method& m, int row, const Prep& q, const Shape64& s, const Ray<double>& r) {
    const auto h = row >= 0 ? box::slab_robust_rcp_form(r, q.q64, s, box::RcpForm(row)) : m.f64(r, s);
    return {h.hit, h.t};
  }
  static int shape(const Case& c, int, float* s) {
    const float v[6] = {c.box.lo.x, c.box.lo.y, c.box.lo.z, c.box.hi.x, c.box.hi.y, c.box.hi.z};
    std::copy(v, v + 6, s);
    return 6;
  }
};

struct SphereGlue {
  static constexpr Primitive kP = Primitive::sphere;
  using Case = SphereCase;
  using Method = SphereMethod;
  using Shape = Sphere<float>;
  static LanesFn<Shape> lanes_f32(const Method& m) { return sphere_lanes_f32(m.info.name); }
  static LanesFn64<Shape> lanes_f64(const Method&) { return nullptr; }
  static const Shape& member(const Case& c, int) { return c.sphere; }
  static MethodList<Method> methods() { return sphere_methods(); }
  using Prep = NoPrep;
  static Prep prepare(const Case&, const Ray<double>&) { return {}; }
  static int prepared_row(const Method&) { return -1; }
  static int count(const Case&) { return 1; }
  static Answer ask(const Case& c, int) { return oracle::sphere(c.ray, c.sphere, oracle::kT32); }
  static Outcome f32(const Method& m, int, const Prep&, const Case& c, int) {
    const auto h = m.f32(c.ray, c.sphere);
    return {h.hit, double(h.t)};
  }
  using Shape64 = Sphere<double>;
  static Shape64 wide(const Case& c, int) { return {W(c.sphere.c), double(c.sphere.r)}; }
  static Outcome f64(const Method& m, int, const Prep&, const Shape64& s, const Ray<double>& r) {
    const auto h = m.f64(r, s);
    return {h.hit, h.t};
  }
  static int shape(const Case& c, int, float* s) {
    s[0] = c.sphere.c.x; s[1] = c.sphere.c.y; s[2] = c.sphere.c.z; s[3] = c.sphere.r;
    return 4;
  }
};

struct PatchGlue {
  static constexpr Primitive kP = Primitive::patch;
  using Case = PatchCase;
  using Method = PatchMethod;
  using Shape = Patch<float>;
  static LanesFn<Shape> lanes_f32(const Method& m) { return patch_lanes_f32(m.info.name); }
  static LanesFn64<Shape> lanes_f64(const Method& m) { return patch_lanes_f64(m.info.name); }
  static const Shape& member(const Case& c, int) { return c.patch; }
  static MethodList<Method> methods() { return patch_methods(); }
  using Prep = NoPrep;
  static Prep prepare(const Case&, const Ray<double>&) { return {}; }
  static int prepared_row(const Method&) { return -1; }
  static int count(const Case&) { return 1; }
  static Answer ask(const Case& c, int) { return oracle::patch(c.ray, c.patch, oracle::kT32); }
  static Outcome f32(const Method& m, int, const Prep&, const Case& c, int) {
    const auto h = m.f32(c.ray, c.patch);
    return {h.hit, double(h.t)};
  }
  using Shape64 = Patch<double>;
  static Shape64 wide(const Case& c, int) {
    const auto& p = c.patch;
    return {W(p.p00), W(p.p10), W(p.p01), W(p.p11)};
  }
  static Outcome f64(const Method& m, int, const Prep&, const Shape64& s, const Ray<double>& r) {
    const auto h = m.f64(r, s);
    return {h.hit, h.t};
  }
  static int shape(const Case& c, int, float* s) {
    const auto& p = c.patch;
    const float v[12] = {p.p00.x, p.p00.y, p.p00.z, p.p10.x, p.p10.y, p.p10.z,
                         p.p01.x, p.p01.y, p.p01.z, p.p11.x, p.p11.y, p.p11.z};
    std::copy(v, v + 12, s);
    return 12;
  }
};

// The 8x8 bit matrix x (byte r, bit c: row r, column c) transposed: byte c, bit r (three
// exchange steps of the off-diagonal blocks: 1x1 within 2x2, 2x2 within 4x4, 4x4 within 8x8).
constexpr std::uint64_t transpose8x8(std::uint64_t x) {
  std::uint64_t t = (x ^ (x >> 7)) & 0x00AA00AA00AA00AAull;
  x = x ^ t ^ (t << 7);
  t = (x ^ (x >> 14)) & 0x0000CCCC0000CCCCull;
  x = x ^ t ^ (t << 14);
  t = (x ^ (x >> 28)) & 0x00000000F0F0F0F0ull;
  return x ^ t ^ (t << 28);
}
static_assert(transpose8x8(0x0000000000000002ull) == 0x0000000000000100ull, "row 0 column 1 -> row 1 column 0");
static_assert(transpose8x8(0x8000000000000000ull) == 0x8000000000000000ull, "the diagonal stays");
static_assert(transpose8x8(0x0100000000000000ull) == 0x0000000000000080ull, "row 7 column 0 -> row 0 column 7");

// ---- findings: kinds, rows, selections ---------------------------------------------------------
enum Kind : std::uint8_t { kFalseMiss, kFalseHit, kNanT, kOutOfRange, kTError, kLeak, kKinds, kWorstT = kKinds };
const char* const kKindNames[] = {"false_miss", "false_hit", "nan_t", "out_of_range", "t_error", "leak", "worst_t"};

int kind_of(std::string_view name) {
  for (int i = 0; i <= kWorstT; ++i)
    if (name == kKindNames[i]) return i;
  return -1;
}

std::size_t first_share(std::uint64_t per_cell) { return std::size_t((per_cell + 1) / 2); }

std::uint64_t hash_text(std::string_view s) {  // FNV-1a, for the cell's part of the priority
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (char c : s) h = (h ^ std::uint8_t(c)) * 0x100000001b3ull;
  return h;
}

// Per (family, method, precision) cell: a selection per kind and the worst t error.
struct CellFindings {
  Selection kinds[kKinds];
  Rep worst;
  bool has_worst = false;
  void offer_worst(const Rep& r) {
    if (!has_worst || r.ulps > worst.ulps || (r.ulps == worst.ulps && key_less(r, worst))) {
      worst = r;
      has_worst = true;
    }
  }
};

// One file per (method, precision), shared by the workers in --all-findings mode: each worker
// formats rows into its own buffer and appends whole buffers with write(2) under the file's lock
// (rows never interleave).
struct FindingsFile {
  int fd = -1;
  std::mutex mu;
  ~FindingsFile() { if (fd >= 0) ::close(fd); }
};

// Writes all of [p, p + n); the errno of a failure, 0 on success (EINTR, from the campaign's
// signal handlers, retried).
int write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += w;
    n -= std::size_t(w);
  }
  return 0;
}

// writev of all of iov[0, n) (n may exceed IOV_MAX); the errno of a failure, 0 on success (EINTR
// retried). Consumes iov: partly written entries are advanced in place.
int writev_all(int fd, struct iovec* iov, std::size_t n) {
  constexpr std::size_t kMaxIov = 1024;  // POSIX's IOV_MAX floor is 16; Linux's is 1024
  while (n > 0) {
    const ssize_t w = ::writev(fd, iov, int(std::min(n, kMaxIov)));
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    std::size_t left = std::size_t(w);
    while (n > 0 && left >= iov->iov_len) {
      left -= iov->iov_len;
      ++iov;
      --n;
    }
    if (n > 0) {
      iov->iov_base = static_cast<char*>(iov->iov_base) + left;
      iov->iov_len -= left;
    }
  }
  return 0;
}

// A row is at most kMaxRow characters (an id of at most 30, 20 numbers of at most
// kHexMaxChars + 1, the kind, class and hit of at most 30, t and ulps); a buffer is written out
// before a row (and the formatter's scratch bytes, io::kHexScratch) could overflow it.
constexpr std::size_t kMaxRow = 30 + 21 * (io::kHexMaxChars + 1) + 30 + 24;
constexpr std::size_t kBufBytes = 1 << 16;
static_assert(kBufBytes > 2 * (kMaxRow + io::kHexScratch));
struct RowBuffer {
  std::unique_ptr<char[]> data{new char[kBufBytes]};
  std::size_t size = 0;
};

std::string header_line(Primitive p) {
  static const char* ray = "ox,oy,oz,dx,dy,dz,tmin,tmax";
  static const char* shapes[] = {"ax,ay,az,bx,by,bz,cx,cy,cz", "minx,miny,minz,maxx,maxy,maxz",
                                 "cx,cy,cz,r",
                                 "p00x,p00y,p00z,p10x,p10y,p10z,p01x,p01y,p01z,p11x,p11y,p11z"};
  return std::string("id,") + ray + "," + shapes[int(p)] + ",kind,class,hit,t,ulps\n";
}

std::string findings_name(const std::string& method, int prec) {
  return method + (prec == 0 ? "-f32.csv" : "-f64.csv");
}

// Formats findings rows of one primitive: the id and the case's numbers once per case and member
// (the ray's once per case), reused by every method's row.
template <class G> struct RowFormatter {
  using Case = typename G::Case;
  char prefix[kMaxGroup][kMaxRow + io::kHexScratch];
  std::size_t prefix_len[kMaxGroup];
  std::uint64_t prefix_case[kMaxGroup];
  char ray_text[8 * (io::kHexMaxChars + 1) + io::kHexScratch];  // ",ox,...,tmax" of ray_case
  std::size_t ray_len = 0;
  std::uint64_t ray_case = ~std::uint64_t(0);
  RowFormatter() { for (auto& k : prefix_case) k = ~std::uint64_t(0); }

  // ",kind,class,hit," of every kind, class and hit, made once: a row copies its text whole
  // (at most 30 characters, less than the scratch room a row has).
  static constexpr int kClasses = int(Class::invalid) + 1;
  struct Middle { char text[32]; std::size_t len; };
  static const Middle& middle(int kind, Class cls, bool hit) {
    struct Table {
      Middle m[kWorstT + 1][kClasses][2];
      Table() {
        for (int k = 0; k <= kWorstT; ++k)
          for (int c = 0; c < kClasses; ++c)
            for (int h = 0; h < 2; ++h) {
              const std::string t = std::string(",") + kKindNames[k] + "," + oracle::class_name(Class(c)) + (h ? ",1," : ",0,");
              Middle& e = m[k][c][h];
              if (t.size() > sizeof e.text) throw std::logic_error("a kind or class name too long for a findings row");
              std::memset(e.text, 0, sizeof e.text);
              std::memcpy(e.text, t.data(), t.size());
              e.len = t.size();
            }
      }
    };
    static const Table t;
    return t.m[kind][int(cls)][hit];
  }

  // Writes one row at p (at most kMaxRow + kHexScratch bytes of room); returns the end.
  char* row(char* p, const Case& c, int fam, std::uint64_t k, int member, int kind, Class cls, bool hit, double t,
            std::uint64_t ulps, bool f32) {
    const std::size_t pm = std::size_t(member < 0 ? 0 : member);
    char* const pre = prefix[pm];
    if (prefix_case[pm] != k) {
      prefix_case[pm] = k;
      const std::string& name = family_names(G::kP)[std::size_t(fam)];
      char* q = pre;
      std::memcpy(q, name.data(), name.size());
      q += name.size();
      char num[24];
      int nd = 0;
      std::uint64_t kk = k;
      do { num[nd++] = char('0' + kk % 10); kk /= 10; } while (kk);
      while (nd) *q++ = num[--nd];
      if (member >= 0) *q++ = char('a' + member);
      if (ray_case != k) {  // the ray's text is shared by every member of a group
        ray_case = k;
        const float ray[8] = {c.ray.o.x, c.ray.o.y, c.ray.o.z, c.ray.d.x, c.ray.d.y, c.ray.d.z, c.ray.tmin, c.ray.tmax};
        char* r = ray_text;
        for (float v : ray) { *r++ = ','; r = io::format_hex(r, v); }
        ray_len = std::size_t(r - ray_text);
      }
      std::memcpy(q, ray_text, ray_len);
      q += ray_len;
      float s[12];
      const int n = G::shape(c, int(pm), s);
      for (int i = 0; i < n; ++i) { *q++ = ','; q = io::format_hex(q, s[i]); }
      prefix_len[pm] = std::size_t(q - pre);
    }
    std::memcpy(p, pre, prefix_len[pm]);
    p += prefix_len[pm];
    const Middle& m = middle(kind, cls, hit);
    std::memcpy(p, m.text, sizeof m.text);
    p += m.len;
    p = f32 ? io::format_hex(p, float(t)) : io::format_hex(p, t);
    *p++ = ',';
    if (kind == kTError || kind == kWorstT) {
      char num[24];
      int nd = 0;
      std::uint64_t u = ulps;
      do { num[nd++] = char('0' + u % 10); u /= 10; } while (u);
      while (nd) *p++ = num[--nd];
    }
    *p++ = '\n';
    return p;
  }
};

// One offer a worker keeps for the run's set: selection sel = cell * kKinds + kind, with its
// priority unless it could be among the first.
struct PendingRep { Rep r; std::uint64_t prio; std::uint32_t sel; bool first; };

// The representatives of a campaign or a merge: [family][method][precision]. A worker's set holds
// its worst t per cell and, since its last share (Runner::share), the offers that were within the
// run's selections' bounds as of that share, in one buffer (at most a chunk's findings): the run's
// selections do the cutting, so a finding's priority is computed once, here.
struct FindingsSet {
  std::size_t F = 0, M = 0;
  std::vector<CellFindings> cells;  // (fi * M + mi) * 2 + prec
  std::vector<PendingRep> pending;      // a worker's
  std::vector<SelectionBounds> bounds;  // a worker's: per selection, the run's as of the last share
  std::vector<std::uint32_t> bounds_share;  // a worker's: per selection, the share that last set its bounds
  std::uint64_t inner_k = ~std::uint64_t(0), inner_h = 0;  // PrioKey::inner of the last (case, member)
  std::int8_t inner_member = 0;
  void resize(std::size_t f, std::size_t m) {
    F = f;
    M = m;
    cells.assign(F * M * 2, CellFindings{});
  }
  CellFindings& at(std::size_t fi, std::size_t mi, int p) { return cells[(fi * M + mi) * 2 + std::size_t(p)]; }
  // A worker's offer to selection sel (of priority key pk).
  void offer_pending(const Rep& r, std::size_t sel, std::size_t nf, std::size_t ns, const PrioKey& pk) {
    if (bounds.empty()) [[unlikely]] open_bounds();
    const SelectionBounds& b = bounds[sel];
    if (nf > 0 && b.first_open(r)) {
      pending.push_back({r, 0, std::uint32_t(sel), true});
      return;
    }
    if (ns == 0) return;
    if (r.k != inner_k || r.member != inner_member) {  // a case's offers come together
      inner_k = r.k;
      inner_member = r.member;
      inner_h = PrioKey::inner(r);
    }
    const std::uint64_t prio = pk.of_inner(inner_h);
    if (b.sample_open(r, prio)) pending.push_back({r, prio, std::uint32_t(sel), false});
  }
  [[gnu::noinline]] void open_bounds() { bounds.resize(cells.size() * kKinds); }  // a worker's first offer
};

struct Priority {  // the sample's hash: (seed, cell, kind, case, member)
  std::uint64_t seed;
  std::vector<std::uint64_t> cell;  // per (fi, mi, prec, kind)
  std::size_t M = 0;
  Priority(std::uint64_t s, const std::vector<std::string>& fams, const std::vector<std::string>& methods) : seed(s), M(methods.size()) {
    for (const auto& f : fams)
      for (const auto& m : methods)
        for (const char* p : {"f32", "f64"})
          for (int k = 0; k < kKinds; ++k) cell.push_back(hash_text(f + "/" + m + "/" + p + "/" + kKindNames[k]));
  }
  PrioKey key(std::size_t fi, std::size_t mi, int p, int kind) const {
    return key(((fi * M + mi) * 2 + std::size_t(p)) * kKinds + std::size_t(kind));
  }
  PrioKey key(std::size_t sel) const { return {seed, cell[sel]}; }  // sel = cell * kKinds + kind
};

// Cuts every selection of the set to its quota and sorts its parts by case and member (before
// the set is written). That of cell i = (fi * M + mi) * 2 + precision, with nf =
// first_share(per_cell), ns the rest.
void finalize_cell(FindingsSet& set, std::size_t i, std::size_t nf, std::size_t ns, const Priority& prio) {
  const std::size_t fi = i / (2 * set.M), mi = i / 2 % set.M;
  for (int kind = 0; kind < kKinds; ++kind) {
    Selection& s = set.cells[i].kinds[kind];
    s.finalize(nf, ns, prio.key(fi, mi, int(i % 2), kind));
    sort_by_case(s.first);
    sort_by_case(s.sample);  // sample_prio no longer matches: written, not offered
    std::vector<std::uint64_t>().swap(s.sample_prio);
  }
}
void finalize(FindingsSet& set, std::uint64_t per_cell, const Priority& prio) {
  const std::size_t nf = first_share(per_cell), ns = std::size_t(per_cell) - nf;
  for (std::size_t i = 0; i < set.cells.size(); ++i) finalize_cell(set, i, nf, ns, prio);
}

// One representative's rows in a file: its case, then sub = (member + 1) << 16 | kind << 8 |
// file (a leak, member -1, before its case's other rows), the family and the representative.
struct RowItem { std::uint64_t k; std::uint32_t sub; std::uint16_t fi; const Rep* r; };
inline bool item_less(const RowItem& x, const RowItem& y) { return x.k != y.k ? x.k < y.k : x.sub < y.sub; }

// Sorts v by item_less, through tmp: a counting pass puts the items into at most 2 v.size()
// buckets of equal spans of cases, then each bucket is sorted on its own, by insertion (mostly
// one case's few rows) or, when many crowd into one, std::sort. O(n) when the cases are spread
// (a range's usually are), O(n log n) at worst; `at` is the buckets' scratch.
void sort_items(std::vector<RowItem>& v, std::vector<RowItem>& tmp, std::vector<std::uint32_t>& at) {
  const std::size_t n = v.size();
  if (n < 2) return;
  std::uint64_t lo = v[0].k, hi = v[0].k;
  for (const RowItem& x : v) {
    lo = std::min(lo, x.k);
    hi = std::max(hi, x.k);
  }
  const int shift = std::max(0, int(std::bit_width(hi - lo)) - int(std::bit_width(n)));
  const std::size_t nb = std::size_t((hi - lo) >> shift) + 1;  // < 2^bit_width(n) <= 2n
  at.assign(nb + 1, 0);
  for (const RowItem& x : v) ++at[((x.k - lo) >> shift) + 1];
  for (std::size_t b = 0; b < nb; ++b) at[b + 1] += at[b];
  tmp.resize(n);
  for (const RowItem& x : v) tmp[at[(x.k - lo) >> shift]++] = x;  // at[b] ends as bucket b's end
  for (std::size_t b = 0, begin = 0; b < nb; begin = at[b++]) {
    RowItem* const first = tmp.data() + begin;
    RowItem* const last = tmp.data() + at[b];
    if (last - first > 16) {
      std::sort(first, last, item_less);
      continue;
    }
    for (RowItem* i = first + 1; i < last; ++i)
      for (RowItem* j = i; j > first && item_less(*j, j[-1]); --j) std::swap(*j, j[-1]);
  }
  v.swap(tmp);
}

// Writes the representatives, one file per (method, precision), rows sorted by case, member and
// kind; each file beside its name, then renamed. The rows of all the files are cut into ranges of
// cases of about kRange rows (from every kEvery-th key of the selections, sorted by case); each of
// `threads` workers, started once, takes the next range, gathers its rows from every selection
// (reading each on from where its previous range ended), sorts them by case, member, kind and
// file (sort_items), formats them into per-file text (a case regenerated,
// its numbers formatted and, for a leak, its members' classes asked once for all the files that
// hold it), waits for the range's turn and appends the text to the files: the same bytes whatever
// the number of threads, and the text in memory is a range's per worker. Meanwhile a thread per
// file flushes what is written (fdatasync), so the disk's work overlaps the formatting and the
// final fsync waits for the last MB of each file, not the whole output. The set is consumed.
template <class G>
void write_representatives(const std::string& dir, const Campaign& c, const std::vector<int>& fam_index,
                           FindingsSet& fs_, int threads) {
  using Case = typename G::Case;
  const fs::path fdir = fs::path(dir) / "findings";
  fs::create_directories(fdir);
  const std::size_t nfiles = c.methods.size() * 2;
  // Each selection (and worst t) is a source of rows sorted by case and member; sub = kind << 8 |
  // file orders a case's rows after the member.
  struct Source { const Rep* begin; const Rep* end; std::uint32_t sub; std::uint16_t fi; };
  std::vector<Source> src;
  for (std::size_t mi = 0; mi < c.methods.size(); ++mi)
    for (int p = 0; p < 2; ++p) {
      const auto file = std::uint32_t(mi * 2 + std::size_t(p));
      for (std::size_t fi = 0; fi < c.families.size(); ++fi) {
        CellFindings& cf = fs_.cells[(fi * fs_.M + mi) * 2 + std::size_t(p)];
        for (int kind = 0; kind < kKinds; ++kind)
          for (std::vector<Rep>* v : {&cf.kinds[kind].first, &cf.kinds[kind].sample}) {
            if (!std::is_sorted(v->begin(), v->end(), key_less)) std::sort(v->begin(), v->end(), key_less);  // finalize_cell sorts: checked, not assumed
            if (!v->empty())
              src.push_back({v->data(), v->data() + v->size(), std::uint32_t(kind) << 8 | file, std::uint16_t(fi)});
          }
        if (cf.has_worst) src.push_back({&cf.worst, &cf.worst + 1, std::uint32_t(kWorstT) << 8 | file, std::uint16_t(fi)});
      }
    }
  // Range r is the cases [start[r], start[r + 1]) (the last to the end), of about kRange rows: a
  // leak stands for a row per member, counted as kMaxGroup (its members are known only once the
  // case is regenerated), so a range's text is bounded by the rows, not the representatives.
  constexpr std::size_t kRange = 4096;
  constexpr std::size_t kEvery = 64;
  std::vector<std::uint64_t> start{0};
  {
    std::vector<std::pair<std::uint64_t, std::size_t>> keys;  // (case, the rows it stands for)
    for (const Source& s : src) {
      const std::size_t w = (s.sub >> 8) == kLeak ? std::size_t(kMaxGroup) : 1, step = std::max<std::size_t>(1, kEvery / w);
      for (std::size_t i = 0, n = std::size_t(s.end - s.begin); i < n; i += step)
        keys.push_back({s.begin[i].k, std::min(step, n - i) * w});
    }
    std::sort(keys.begin(), keys.end());
    std::size_t rows = 0;
    for (const auto& [k, n] : keys) {
      if (rows >= kRange && k > start.back()) {
        start.push_back(k);
        rows = 0;
      }
      rows += n;
    }
  }
  const std::size_t R = start.size();
  // Each file is written beside its name, flushed to disk and renamed over it at the end; on any
  // failure every temporary is removed and the old files stay.
  std::vector<std::string> path(nfiles), tmp(nfiles);
  std::vector<int> fd(nfiles, -1);
  auto discard = [&] {
    for (std::size_t f = 0; f < nfiles; ++f)
      if (fd[f] >= 0) {
        ::close(fd[f]);
        ::unlink(tmp[f].c_str());
        fd[f] = -1;
      }
  };
  const std::string head = header_line(G::kP);
  for (std::size_t f = 0; f < nfiles; ++f) {
    path[f] = (fdir / findings_name(c.methods[f / 2], int(f % 2))).string();
    tmp[f] = path[f] + ".tmp-" + std::to_string(::getpid());
    fd[f] = ::open(tmp[f].c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    const int e = fd[f] < 0 ? errno : write_all(fd[f], head.data(), head.size());
    if (e) {
      discard();
      throw io::FileError("cannot write " + path[f] + ": " + io::errno_text(e));
    }
  }
  std::mutex err_mu;
  std::exception_ptr err;
  std::atomic<bool> failed{false};
  auto keep_error = [&] {
    std::lock_guard<std::mutex> lock(err_mu);
    if (!err) err = std::current_exception();
    failed.store(true);
  };
  // A range's text, of every file, in blocks kept from range to range: no buffer outgrown and
  // copied, and the memory touched again and again is the largest range's (in cache while the
  // rows are appended to the files).
  constexpr std::size_t kBlock = std::size_t(1) << 16;
  static_assert(kBlock >= kMaxGroup * (kMaxRow + io::kHexScratch), "a leak's rows fit in a block");
  struct Text {
    std::vector<std::unique_ptr<char[]>> blocks;
    std::size_t used = 0;  // blocks[used - 1] is the one being filled
    char* end = nullptr;   // of that block's text
    char* room(std::size_t n) {  // at least n (<= kBlock) bytes free at the returned end
      if (used == 0 || std::size_t(blocks[used - 1].get() + kBlock - end) < n) {
        if (used == blocks.size()) blocks.emplace_back(new char[kBlock]);
        end = blocks[used++].get();
      }
      return end;
    }
    void clear() { used = 0; end = nullptr; }
  };
  using Item = RowItem;
  // The range's text is in case order; each file's rows are segments of it, appended to the file
  // with writev. A worker holds a range's text once, not a buffer per file (the sum of each file's
  // largest range, which grew with the campaign's length).
  struct Segment { const char* p; std::size_t len; std::uint32_t file; };
  struct Worker {
    std::vector<std::pair<std::uint32_t, std::size_t>> wrote;  // (file, bytes) appended in the turn
    std::vector<std::uint32_t> wake;  // files with kSyncBytes appended since their last flush began
    RowFormatter<G> fmt;
    Case c;
    std::vector<const Rep*> at;  // per source: its first representative not in an earlier range
    std::vector<Item> items, sorted;
    std::vector<std::uint32_t> buckets;
    Text text;
    std::vector<Segment> segs;
    std::vector<std::uint32_t> order;  // segs by file, then text order
    std::vector<struct iovec> iov;
  };
  auto format_range = [&](std::size_t r, Worker& w) {
    w.items.clear();
    if (w.at.empty())
      for (const Source& s : src) w.at.push_back(s.begin);
    const std::uint64_t lo = start[r];
    const bool last = r + 1 == R;
    const std::uint64_t hi = last ? 0 : start[r + 1];
    auto below = [](const Rep& x, std::uint64_t k) { return x.k < k; };
    for (std::size_t i = 0; i < src.size(); ++i) {  // a worker's ranges ascend: each source is read on from where it was
      const Source& s = src[i];
      const Rep* q = w.at[i];
      if (q != s.end && q->k < lo) q = std::lower_bound(q, s.end, lo, below);
      for (; q != s.end && (last || q->k < hi); ++q) w.items.push_back({q->k, std::uint32_t(q->member + 1) << 16 | s.sub, s.fi, q});
      w.at[i] = q;
    }
    sort_items(w.items, w.sorted, w.buckets);
    constexpr std::size_t kRoom = kMaxRow + io::kHexScratch;
    Class cls[kMaxGroup] = {};
    std::uint64_t have = ~std::uint64_t(0), have_cls = ~std::uint64_t(0);
    for (const Item& it : w.items) {
      const Rep& rep = *it.r;
      const std::size_t file = it.sub & 0xff;
      const int fam = fam_index[it.fi], kind = int(it.sub >> 8 & 0xff);
      const bool f32 = file % 2 == 0;
      Text& text = w.text;
      if (rep.k != have) {
        generate(fam, c.seed, rep.k, w.c);
        have = rep.k;
      }
      const int n = kind == kLeak ? G::count(w.c) : 1;
      char* const at = text.room(std::size_t(n) * kRoom);
      char* p = at;
      if (kind == kLeak) {  // a row per member, each with its exact class
        if (have_cls != rep.k) {
          for (int j = 0; j < n; ++j) cls[j] = G::ask(w.c, j).cls;
          have_cls = rep.k;
        }
        for (int j = 0; j < n; ++j) p = w.fmt.row(p, w.c, fam, rep.k, j, kLeak, cls[j], false, 0, 0, f32);
      } else {
        p = w.fmt.row(p, w.c, fam, rep.k, rep.member, kind, rep.cls, rep.hit, rep.t, rep.ulps, f32);
      }
      text.end = p;
      if (!w.segs.empty() && w.segs.back().file == file && w.segs.back().p + w.segs.back().len == at)
        w.segs.back().len += std::size_t(p - at);
      else
        w.segs.push_back({at, std::size_t(p - at), std::uint32_t(file)});
    }
    // Each file's segments in text order (a counting sort by file).
    std::vector<std::uint32_t> first(nfiles + 1, 0);
    for (const Segment& g : w.segs) ++first[g.file + 1];
    for (std::size_t f = 0; f < nfiles; ++f) first[f + 1] += first[f];
    w.order.resize(w.segs.size());
    for (std::size_t i = 0; i < w.segs.size(); ++i) w.order[first[w.segs[i].file]++] = std::uint32_t(i);
  };
  std::vector<int> file_err(nfiles, 0), sync_err(nfiles, 0);
  std::mutex turn_mu;
  std::condition_variable turn_cv;
  std::unique_ptr<std::condition_variable[]> sync_cv(new std::condition_variable[nfiles]);
  std::size_t turn = 0;  // the range whose text is appended next
  bool formatted = false;
  // Per file, under turn_mu: the bytes appended, and those appended when its last flush began.
  std::vector<std::uint64_t> written(nfiles, head.size()), synced(nfiles, 0);
  constexpr std::uint64_t kSyncBytes = std::uint64_t(1) << 20;
  std::atomic<std::size_t> next_range{0};
  auto work = [&] {
    try {
      auto w = std::make_unique<Worker>();
      for (std::size_t r; (r = next_range.fetch_add(1)) < R;) {
        if (!failed.load()) {
          try {
            format_range(r, *w);
          } catch (...) {
            keep_error();
          }
        }
        {
          std::unique_lock<std::mutex> lock(turn_mu);
          turn_cv.wait(lock, [&] { return turn == r; });
        }
        // Range r's turn: no other worker writes until it passes.
        for (std::size_t i = 0; i < w->order.size();) {
          const std::uint32_t f = w->segs[w->order[i]].file;
          w->iov.clear();
          std::size_t bytes = 0;
          for (; i < w->order.size() && w->segs[w->order[i]].file == f; ++i) {
            const Segment& g = w->segs[w->order[i]];
            w->iov.push_back({const_cast<char*>(g.p), g.len});
            bytes += g.len;
          }
          if (!failed.load() && !file_err[f]) {
            file_err[f] = writev_all(fd[f], w->iov.data(), w->iov.size());
            w->wrote.push_back({f, bytes});
          }
        }
        w->text.clear();
        w->segs.clear();
        w->order.clear();
        {
          std::lock_guard<std::mutex> lock(turn_mu);
          turn = r + 1;
          for (const auto& [f, n] : w->wrote)
            if ((written[f] += n) >= synced[f] + kSyncBytes) w->wake.push_back(f);
        }
        turn_cv.notify_all();
        for (std::uint32_t f : w->wake) sync_cv[f].notify_one();
        w->wrote.clear();
        w->wake.clear();
      }
    } catch (...) {
      keep_error();  // only the Worker's allocation: before any range is claimed
    }
  };
  // A thread per file flushes it (fdatasync) each time kSyncBytes more are appended while the
  // workers format, then fsyncs it once they are done: the flushes (mostly waits for the disk)
  // overlap the formatting and each other, and the final fsync waits for the last MB, not the
  // whole file. Flushes, not only started writes (sync_file_range): a disk may make the data
  // durable only at the flush, which then waited for the whole output at the end.
  std::vector<std::thread> syncers;
  for (std::size_t f = 0; f < nfiles; ++f)
    syncers.emplace_back([&, f] {
      {
        std::unique_lock<std::mutex> lock(turn_mu);
        for (;;) {
          sync_cv[f].wait(lock, [&] { return formatted || written[f] >= synced[f] + kSyncBytes; });
          if (formatted) break;
          synced[f] = written[f];
          lock.unlock();
          if (!sync_err[f] && ::fdatasync(fd[f]) != 0) sync_err[f] = errno;
          lock.lock();
        }
      }
      // The workers are done with the file (formatted is set after they are joined).
      if (!sync_err[f] && !file_err[f] && ::fsync(fd[f]) != 0) sync_err[f] = errno;
    });
  {
    std::vector<std::thread> pool;
    const std::size_t T = std::size_t(std::max(1, threads));
    for (std::size_t t = 1; t < T && t < R; ++t) pool.emplace_back(work);
    work();
    for (auto& th : pool) th.join();
  }
  {
    std::lock_guard<std::mutex> lock(turn_mu);
    formatted = true;
  }
  for (std::size_t f = 0; f < nfiles; ++f) sync_cv[f].notify_one();
  std::vector<CellFindings>().swap(fs_.cells);  // consumed: every row is formatted
  for (auto& th : syncers) th.join();
  for (std::size_t f = 0; f < nfiles; ++f)  // a failed flush is reported once: kept
    if (!file_err[f]) file_err[f] = sync_err[f];
  for (std::size_t f = 0; f < nfiles; ++f) {
    if (err) break;
    if (file_err[f]) {
      discard();
      throw io::FileError("cannot write " + path[f] + ": " + io::errno_text(file_err[f]));
    }
  }
  if (err) {
    discard();
    std::rethrow_exception(err);
  }
  for (std::size_t f = 0; f < nfiles; ++f) {
    const int e = ::close(fd[f]) != 0 ? errno : 0;
    fd[f] = -1;
    if (e) {
      ::unlink(tmp[f].c_str());
      discard();
      throw io::FileError("cannot write " + path[f] + ": " + io::errno_text(e));
    }
  }
  // The files are on disk; renamed, then the directory flushed once (io::commit_temp flushes it
  // per file). The caller's INCOMPLETE marker covers the renames until it is removed.
  for (std::size_t f = 0; f < nfiles; ++f)
    if (::rename(tmp[f].c_str(), path[f].c_str()) != 0) {
      const int e = errno;
      for (std::size_t g = f; g < nfiles; ++g) ::unlink(tmp[g].c_str());
      throw io::FileError("cannot write " + path[f] + ": " + io::errno_text(e));
    }
  const int dfd = ::open(fdir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  const int e = dfd < 0 ? errno : (::fsync(dfd) != 0 ? errno : 0);
  if (dfd >= 0) ::close(dfd);
  if (e) throw io::FileError("cannot write " + fdir.string() + ": " + io::errno_text(e));
}

// ---- reading findings files back (merge, resume) -------------------------------------------------
// Every row of a campaign's findings files, checked: the columns, the id (family, case index,
// member), that the case belongs to the record's families and shards, that its numbers are the
// case regenerated from (seed, index), the kind and class names, hit, t and ulps; then the counts
// per (family, kind) against the record's statistics (all of them, or min(count, cap)
// representatives, and one worst_t per cell with ULP statistics). Calls add(fi, mi, p, kind, rep)
// per finding (a leak group once). Throws std::invalid_argument naming file and line.
template <class G, class Add>
void read_findings(const std::string& dir, const Campaign& c, const std::vector<int>& fam_index, Add add) {
  using Case = typename G::Case;
  const fs::path fdir = fs::path(dir) / "findings";
  std::set<std::string> expected;
  for (const auto& m : c.methods)
    for (int p = 0; p < 2; ++p) expected.insert(findings_name(m, p));
  if (!fs::is_directory(fdir)) throw std::invalid_argument(dir + ": no findings/ directory");
  for (const auto& e : fs::directory_iterator(fdir)) {
    const std::string n = e.path().filename().string();
    if (!expected.count(n))
      throw std::invalid_argument(e.path().string() + ": not a findings file of this campaign (methods " +
                                  std::to_string(c.methods.size()) + ", f32 and f64)");
  }
  const std::size_t F = c.families.size(), M = c.methods.size();
  std::map<std::string, std::size_t> fam_of;
  for (std::size_t i = 0; i < F; ++i) fam_of[c.families[i]] = i;
  const std::vector<std::string> want_extra = {"kind", "class", "hit", "t", "ulps"};
  auto regen = std::make_unique<Case>();
  for (std::size_t mi = 0; mi < M; ++mi)
    for (int p = 0; p < 2; ++p) {
      const std::string path = (fdir / findings_name(c.methods[mi], p)).string();
      if (!fs::exists(path)) throw std::invalid_argument(path + ": missing");
      std::vector<std::array<std::uint64_t, kWorstT + 1>> counts(F);
      for (auto& a : counts) a.fill(0);
      std::set<std::tuple<std::uint64_t, int, int>> seen;
      std::map<std::uint64_t, std::pair<int, std::uint32_t>> leak_members;  // k -> (n, member mask)
      try {
        io::CaseReader reader(path, G::kP);
        if (reader.extra_columns() != want_extra)
          throw io::CaseFileError(path, 1, 0, "header: the findings columns after the case must be kind,class,hit,t,ulps");
        io::CaseRow row;
        while (reader.next(row)) {
          auto bad = [&](const std::string& why) { throw io::CaseFileError(path, row.line, 0, why); };
          // id: family name, case index, optional member letter
          const std::string& id = row.id;
          const std::size_t d = id.find_first_of("0123456789");
          if (d == std::string::npos || d == 0) bad("id '" + id + "' is not FAMILY<index>[member]");
          const auto fit = fam_of.find(id.substr(0, d));
          if (fit == fam_of.end()) bad("id '" + id + "': family not in this campaign");
          std::size_t e = d;
          while (e < id.size() && std::isdigit(static_cast<unsigned char>(id[e]))) ++e;
          std::uint64_t k = 0;
          try {
            k = io::parse_unsigned(std::string_view(id).substr(d, e - d), 0, ~std::uint64_t(0));
          } catch (const std::invalid_argument& ex) {
            bad("id '" + id + "': " + ex.what());
          }
          int member = -1;
          if (e + 1 == id.size() && id[e] >= 'a' && id[e] < 'a' + kMaxGroup) member = id[e] - 'a';
          else if (e != id.size()) bad("id '" + id + "' is not FAMILY<index>[member]");
          const std::size_t fi = fit->second;
          if (k % F != fi) bad("case " + std::to_string(k) + " is not of family " + c.families[fi]);
          const std::uint64_t chunk = k / kChunk;
          bool owned = false;
          for (int s : c.shards_done) owned = owned || chunk % std::uint64_t(c.shards) == std::uint64_t(s - 1);
          if (!owned) bad("case " + std::to_string(k) + " belongs to another shard");
          if (c.cases_requested && k >= c.cases_requested) bad("case " + std::to_string(k) + " is beyond the campaign's cases");
          if (c.slots_done && chunk / std::uint64_t(c.shards) >= c.slots_done) bad("case " + std::to_string(k) + " is beyond the chunks done");
          // The numbers must be that case, regenerated.
          generate(fam_index[fi], c.seed, k, *regen);
          const int n = G::count(*regen);
          const bool group = is_group_family(G::kP, fam_index[fi]);
          if (group ? (member < 0 || member >= n) : member >= 0) bad("id '" + id + "': wrong member for this case");
          float s[12];
          const int ns = G::shape(*regen, member < 0 ? 0 : member, s);
          const float ray[8] = {regen->ray.o.x, regen->ray.o.y, regen->ray.o.z, regen->ray.d.x,
                                regen->ray.d.y, regen->ray.d.z, regen->ray.tmin, regen->ray.tmax};
          auto same = [](float a, float b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, 4) == 0; };
          for (int i = 0; i < 8; ++i)
            if (!same(row.ray[i], ray[i])) bad("the numbers are not case " + id + " of seed " + std::to_string(c.seed));
          for (int i = 0; i < ns; ++i)
            if (!same(row.shape[i], s[i])) bad("the numbers are not case " + id + " of seed " + std::to_string(c.seed));
          const int kind = kind_of(row.extra[0]);
          if (kind < 0) bad("unknown kind '" + row.extra[0] + "'");
          Rep r;
          r.k = k;
          r.member = std::int8_t(kind == kLeak ? -1 : member);
          bool cls_ok = false;
          for (Class cl : {Class::interior, Class::boundary, Class::miss, Class::degenerate, Class::invalid})
            if (row.extra[1] == oracle::class_name(cl)) { r.cls = cl; cls_ok = true; }
          if (!cls_ok) bad("unknown class '" + row.extra[1] + "'");
          if (row.extra[2] != "0" && row.extra[2] != "1") bad("hit must be 0 or 1");
          r.hit = row.extra[2] == "1";
          try {
            r.t = p == 0 ? double(io::parse_float32(row.extra[3])) : [&] {
              const std::string& tt = row.extra[3];
              if (tt == "nan") return double(NAN);
              if (tt == "inf") return double(INFINITY);
              if (tt == "-inf") return -double(INFINITY);
              return io::parse_real(tt, -HUGE_VAL, HUGE_VAL);
            }();
          } catch (const std::invalid_argument& ex) {
            bad(std::string("t: ") + ex.what());
          }
          if (kind == kTError || kind == kWorstT) {
            try {
              r.ulps = std::uint32_t(io::parse_unsigned(row.extra[4], 0, 0xffffffffu));
            } catch (const std::invalid_argument& ex) {
              bad(std::string("ulps: ") + ex.what());
            }
          } else if (!row.extra[4].empty()) {
            bad("ulps must be empty for kind " + row.extra[0]);
          }
          if (!seen.insert({k, member, kind}).second) bad("row " + id + " " + row.extra[0] + " appears twice");
          if (kind == kLeak) {
            auto& lm = leak_members[k];
            lm.first = n;
            lm.second |= 1u << member;
            if (lm.second == (1u << n) - 1) {  // the whole group: one finding
              ++counts[fi][kLeak];
              add(fi, mi, p, kLeak, r);
            }
          } else {
            ++counts[fi][std::size_t(kind)];
            add(fi, mi, p, kind, r);
          }
        }
      } catch (const io::CaseFileError& ex) {
        throw std::invalid_argument(ex.what());
      }
      for (const auto& [k, lm] : leak_members)
        if (lm.second != (1u << lm.first) - 1)
          throw std::invalid_argument(path + ": leak of case " + std::to_string(k) + " lacks some of its members' rows");
      for (std::size_t fi = 0; fi < F; ++fi) {
        const SummaryCell* cell = c.find(c.methods[mi], p == 0 ? "f32" : "f64", c.families[fi]);
        if (!cell) throw std::invalid_argument(dir + "/campaign.json: no cell for " + c.methods[mi]);
        const CellStats& st = cell->s;
        const std::uint64_t stat[kKinds] = {st.false_miss, st.false_hit, st.nan_t, st.out_of_range, st.t_error, st.leaks};
        for (int kind = 0; kind < kKinds; ++kind) {
          const std::uint64_t want = c.all_findings ? stat[kind] : std::min(stat[kind], c.findings_per_cell);
          if (counts[fi][std::size_t(kind)] != want)
            throw std::invalid_argument(path + ": " + std::to_string(counts[fi][std::size_t(kind)]) + " " + kKindNames[kind] +
                                        " findings of family " + c.families[fi] + ", campaign.json counts " +
                                        std::to_string(stat[kind]) + (c.all_findings ? "" : " (cap " + std::to_string(c.findings_per_cell) + ")") +
                                        ": the file and the record disagree");
        }
        const std::uint64_t worst_want = c.all_findings ? 0 : (st.compared > 0 ? 1 : 0);
        if (counts[fi][kWorstT] != worst_want)
          throw std::invalid_argument(path + ": " + std::to_string(counts[fi][kWorstT]) + " worst_t rows for family " +
                                      c.families[fi] + ", expected " + std::to_string(worst_want) +
                                      ": the file and the record disagree");
      }
    }
}

// ---- the runner -------------------------------------------------------------------------------
struct Uint64Counter { std::atomic<std::uint64_t> v{0}; char pad[56]; };  // one cache line each

// A worker's counts. The counters of every cell and the exact bins of the smallest ULP counts
// (below kLowBins: ~90% of comparisons) sit side by side (Tally, ~170 bytes a cell), so a case's
// checks touch a few cache lines and pages; the rest of each histogram is in a zero-mapped array
// (TailBins) that the kernel maps only where a worker writes (a cell's histogram spans ~9 pages and
// a campaign writes one or two of them; on the development VM a page fault costs ~10 us). The
// counts every method of a family shares (checks, boundary checks, groups) are kept once per
// family (FamilyTally). Merged into the record's cells when the workers are done.
constexpr int kLowBins = 8;
constexpr int kTailChunk = 128;  // bins per chunk of a tail histogram: 1 KB, inside one page
static_assert(UlpHistogram::kBins <= 64 * kTailChunk, "a chunk mask of 64 bits");
static_assert(kLowBins <= UlpHistogram::kExact, "the low bins are exact");
struct Tally {
  CellCounters n;  // its cases, boundary and groups stay 0: they are the family's (FamilyTally)
  std::uint64_t low[kLowBins] = {};  // ULP counts 0..kLowBins-1, not yet in n.bits_sum
  std::uint64_t max_plus1 = 0;       // ulp_max + 1 once a check is compared (0: none yet)
  std::uint64_t chunks = 0;          // the chunks of this cell's TailBins written
};
struct FamilyTally { std::uint64_t checks = 0, boundary = 0, groups = 0; };
class TailBins {  // ncells x kBins counters, anonymous memory: zero until written
 public:
  TailBins() = default;
  TailBins(const TailBins&) = delete;
  TailBins& operator=(const TailBins&) = delete;
  ~TailBins() { if (p_) ::munmap(p_, bytes_); }
  void make(std::size_t ncells) {
    bytes_ = std::max<std::size_t>(1, ncells * std::size_t(UlpHistogram::kBins) * sizeof(std::uint64_t));
    void* m = ::mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) throw std::bad_alloc();
    p_ = static_cast<std::uint64_t*>(m);
  }
  std::uint64_t* cell(std::size_t i) const { return p_ + i * std::size_t(UlpHistogram::kBins); }

 private:
  std::uint64_t* p_ = nullptr;
  std::size_t bytes_ = 0;
};
struct WorkerCounts {
  std::vector<Tally> cells;        // (fi * M + mi) * 2 + precision, as the record's
  std::vector<FamilyTally> fams;   // per family index fi
  TailBins tail;
  void make(std::size_t ncells, std::size_t nfams) {
    cells.assign(ncells, Tally{});
    fams.assign(nfams, FamilyTally{});
    tail.make(ncells);
  }
  void add_ulps(std::size_t i, std::uint64_t ulps) {
    Tally& t = cells[i];
    if (ulps < std::uint64_t(kLowBins)) {
      ++t.low[ulps];
      return;
    }
    const int b = UlpHistogram::bin_of(ulps);
    ++tail.cell(i)[b];
    t.chunks |= std::uint64_t(1) << (b / kTailChunk);
  }
};

// log2(1 + ulps) in units of 2^-kBitsFracBits (the bits sum's fixed point).
const std::array<std::uint32_t, UlpHistogram::kExact> kBitsTable = [] {
  std::array<std::uint32_t, UlpHistogram::kExact> t{};
  for (int i = 0; i < UlpHistogram::kExact; ++i)
    t[std::size_t(i)] = std::uint32_t(std::llround(std::log2(1.0 + i) * (1 << kBitsFracBits)));
  return t;
}();
std::uint64_t bits_fixed(std::uint64_t ulps) {
  if (ulps < std::uint64_t(UlpHistogram::kExact)) return kBitsTable[ulps];
  return std::uint64_t(std::llround(std::log2(1.0 + double(ulps)) * (1 << kBitsFracBits)));
}

// Adds worker cell i of family fi to the record's cell.
void merge_worker_cell(CellStats& into, const WorkerCounts& w, std::size_t i, std::size_t fi) {
  const Tally& t = w.cells[i];
  CellCounters n = t.n;
  n.cases = w.fams[fi].checks;
  n.boundary = w.fams[fi].boundary;
  n.groups = w.fams[fi].groups;
  n.ulp_max = t.max_plus1 > 0 ? t.max_plus1 - 1 : 0;
  for (int b = 0; b < kLowBins; ++b) {
    n.bits_sum += t.low[b] * bits_fixed(std::uint64_t(b));
    into.hist.bins[std::size_t(b)] += t.low[b];
  }
  into.merge_counters(n);
  const std::uint64_t* tail = w.tail.cell(i);
  for (std::uint64_t m = t.chunks; m; m &= m - 1) {  // only the chunks written: the others stay unmapped
    const std::size_t lo = std::size_t(std::countr_zero(m)) * kTailChunk;
    const std::size_t hi = std::min<std::size_t>(lo + kTailChunk, UlpHistogram::kBins);
    for (std::size_t b = lo; b < hi; ++b) into.hist.bins[b] += tail[b];
  }
}

template <class G> class Runner {
 public:
  using Case = typename G::Case;
  using Method = typename G::Method;

  Runner(const CampaignOptions& opt, std::vector<int> fams, std::vector<const Method*> methods)
      : opt_(opt), fams_(std::move(fams)), methods_(std::move(methods)) {
    M_ = methods_.size();
    if (M_ > kMaxMethods) throw std::logic_error("a campaign runs at most 32 methods");
    for (std::size_t mi = 0; mi < M_; ++mi) {
      const Method& m = *methods_[mi];
      rows_.push_back(G::prepared_row(m));
      contract_.push_back(m.info.contract);
      lanes_.push_back(G::lanes_f32(m));
      lanes64_.push_back(G::lanes_f64(m));
      any_lanes_ = any_lanes_ || lanes_.back() || lanes64_.back();
      all_lanes_ = all_lanes_ && lanes_.back() && lanes64_.back();
      const std::uint64_t slots = std::uint64_t(1) << mi | std::uint64_t(1) << (M_ + mi);  // float, double
      for (int cls = 0; cls < kClassCount; ++cls)
        for (bool hit : {false, true}) {
          const Verdict v = verdict(hit, Class(cls), m.info.contract);
          if (v != Verdict::right && v != Verdict::either) (hit ? hit_bad_ : miss_bad_)[cls] |= slots;
        }
    }
    for (int f : fams_) group_.push_back(is_group_family(G::kP, f));
    ncells_ = fams_.size() * M_ * 2;
    nf_ = first_share(opt_.findings_per_cell);
    ns_ = std::size_t(opt_.findings_per_cell) - nf_;
  }

  // Continue from an interrupted record (its statistics, representatives and chunk slots).
  void resume_from(const Campaign& base, FindingsSet reps) {
    base_ = &base;
    reps_ = std::move(reps);
    next_slot_.store(base.slots_done);
    slots_done_.store(base.slots_done);
  }

  Campaign run(OutputDir& out) {
    const auto t0 = std::chrono::steady_clock::now();
    if (opt_.all_findings) {
      out.mark_incomplete("a campaign is appending --all-findings rows (or was killed while it did)");
      open_findings();
    }
    const int T = std::max(1, opt_.threads > 0 ? opt_.threads : int(std::thread::hardware_concurrency()));
    limit_ = opt_.seconds > 0 ? std::numeric_limits<std::uint64_t>::max() : opt_.cases;
    done_ = std::make_unique<Uint64Counter[]>(std::size_t(T));
    checks_ = std::make_unique<Uint64Counter[]>(std::size_t(T));
    Campaign c;
    std::vector<WorkerCounts> counts(static_cast<std::size_t>(T));
    std::vector<FindingsSet> found(static_cast<std::size_t>(T));  // each worker's since its last share()
    if (!opt_.all_findings && reps_.cells.empty()) reps_.resize(fams_.size(), M_);
    std::vector<std::thread> workers;
    for (int w = 0; w < T; ++w)
      workers.emplace_back([this, w, &counts, &found] {
        const std::size_t i = std::size_t(w);
        counts[i].make(ncells_, fams_.size());
        work(w, counts[i], found[i]);
      });
    record_cells(c.cells);  // while the workers run
    bool interrupted = false;
    auto last_report = t0;
    while (finished_.load() < T) {
      {  // woken by the last worker to finish, so the run's time does not end on a poll tick
        std::unique_lock<std::mutex> lock(done_mu_);
        done_cv_.wait_for(lock, std::chrono::milliseconds(20), [&] { return finished_.load() >= T; });
      }
      const auto now = std::chrono::steady_clock::now();
      const double elapsed = std::chrono::duration<double>(now - t0).count();
      if (opt_.stop && opt_.stop->load() && !stop_.load()) {
        interrupted = true;
        stop_.store(true);
      }
      if (opt_.seconds > 0 && elapsed >= opt_.seconds) stop_.store(true);
      if (opt_.progress && std::chrono::duration<double>(now - last_report).count() >= 1.0) {
        last_report = now;
        report(T, elapsed, false);
      }
    }
    for (auto& t : workers) t.join();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (opt_.progress) report(T, wall, true);
    files_.clear();  // closes the findings files
    if (const int e = write_errno_.load())
      throw io::FileError("cannot write the findings in " + opt_.out_dir + ": " + io::errno_text(e) +
                          " (the directory is marked INCOMPLETE)");

    c.primitive = G::kP;
    c.seed = opt_.seed;
    c.version = ISECT_VERSION;
    c.generator_revision = kGeneratorRevision;
    for (int f : fams_) c.families.push_back(family_names(G::kP)[std::size_t(f)]);
    for (auto* m : methods_) c.methods.push_back(m->info.name);
    c.cases_requested = opt_.seconds > 0 ? 0 : opt_.cases;
    c.time_limit = opt_.seconds;
    c.shards = opt_.shards;
    c.shards_done = {opt_.shard};
    c.t_error_ulps = opt_.t_error_ulps;
    c.threads = T;
    c.all_findings = opt_.all_findings;
    c.findings_per_cell = opt_.all_findings ? 0 : opt_.findings_per_cell;
    c.slots_done = slots_done_.load();
    for (int w = 0; w < T; ++w) {
      c.cases += done_[std::size_t(w)].v.load();
      c.checks += checks_[std::size_t(w)].v.load();
    }
    c.wall_seconds = wall;
    c.interrupted = interrupted;
    c.oracle_calls = oracle_calls_.load();
    c.oracle_fallbacks = oracle_fallbacks_.load();
    for (const WorkerCounts& w : counts)
      for (std::size_t i = 0; i < ncells_; ++i) merge_worker_cell(c.cells[i].s, w, i, i / (2 * M_));
    counts.clear();
    if (base_) {  // a resumed run: the earlier part's counts and time
      c.cases += base_->cases;
      c.checks += base_->checks;
      c.wall_seconds += base_->wall_seconds;
      c.oracle_calls += base_->oracle_calls;
      c.oracle_fallbacks += base_->oracle_fallbacks;
      for (std::size_t i = 0; i < c.cells.size(); ++i) c.cells[i].s.merge(base_->cells[i].s);
    }
    if (!opt_.all_findings) {
      for (FindingsSet& f : found) share(f, true);  // what the workers' last shares kept
      // Cut to the quotas cell by cell on T threads: the cells are independent.
      std::atomic<std::size_t> next{0};
      std::exception_ptr err;
      std::mutex err_mu;
      auto job = [&] {
        try {
          for (std::size_t i; (i = next.fetch_add(1)) < reps_.cells.size();) finalize_cell(reps_, i, nf_, ns_, *prio_);
        } catch (...) {
          std::lock_guard<std::mutex> lock(err_mu);
          if (!err) err = std::current_exception();
        }
      };
      std::vector<std::thread> pool;
      for (int t = 1; t < T; ++t) pool.emplace_back(job);
      job();
      for (auto& th : pool) th.join();
      if (err) std::rethrow_exception(err);
      found.clear();
      out.mark_incomplete(interrupted ? "an interrupted campaign is writing its files (or was killed while it did)"
                                      : "a campaign is writing its files (or was killed while it did)");
      write_representatives<G>(opt_.out_dir, c, fams_, reps_, T);
      // The run's time includes writing its findings (what a user waits for), as the streamed
      // writes of --all-findings are inside it.
      c.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() +
                       (base_ ? base_->wall_seconds : 0.0);
    }
    write_outputs(opt_.out_dir, c);
    out.clear_incomplete();
    return c;
  }

 private:
  void open_findings() {
    const fs::path dir = fs::path(opt_.out_dir) / "findings";
    fs::create_directories(dir);
    const std::string head = header_line(G::kP);
    files_.clear();
    for (auto* m : methods_)
      for (int p = 0; p < 2; ++p) {
        auto ff = std::make_unique<FindingsFile>();
        const fs::path path = dir / findings_name(m->info.name, p);
        // A resumed run appends to the rows of the chunks already done.
        const int flags = base_ ? (O_WRONLY | O_APPEND | O_CLOEXEC) : (O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC);
        ff->fd = ::open(path.c_str(), flags, 0666);
        if (ff->fd < 0) throw io::FileError("cannot write " + path.string() + ": " + io::errno_text(errno));
        if (!base_)
          if (const int e = write_all(ff->fd, head.data(), head.size()))
            throw io::FileError("cannot write " + path.string() + ": " + io::errno_text(e));
        files_.push_back(std::move(ff));
      }
  }

  void report(int T, double elapsed, bool final) {
    std::uint64_t cases = 0, checks = 0;
    for (int w = 0; w < T; ++w) {
      cases += done_[std::size_t(w)].v.load(std::memory_order_relaxed);
      checks += checks_[std::size_t(w)].v.load(std::memory_order_relaxed);
    }
    const double rate = elapsed > 0 ? double(cases) / elapsed : 0;
    double eta = 0;
    if (opt_.seconds > 0) eta = std::max(0.0, opt_.seconds - elapsed);
    else if (rate > 0) {
      // This shard's share of the cases (every N-th chunk), less what a resumed run had done.
      const double mine = double(opt_.cases) / double(opt_.shards) - (base_ ? double(base_->cases) : 0.0);
      eta = std::max(0.0, (mine - double(cases)) / rate);
    }
    std::fprintf(stderr, "fuzz %s: %llu cases (%llu checks), %.3f M cases/s, %s %.0fs, findings %llu%s",
                 primitive_name(G::kP), (unsigned long long)cases, (unsigned long long)checks,
                 rate / 1e6, final ? "wall" : "ETA", final ? elapsed : eta,
                 (unsigned long long)findings_.load(), isatty(2) && !final ? "   \r" : "\n");
    std::fflush(stderr);
  }

  // Chunk slot s of this shard is the campaign's chunk s * N + (K - 1).
  bool claim(std::uint64_t& lo, std::uint64_t& hi) {
    const std::uint64_t slot = next_slot_.fetch_add(1);
    const std::uint64_t chunk = slot * std::uint64_t(opt_.shards) + std::uint64_t(opt_.shard - 1);
    if (chunk > limit_ / kChunk) return false;
    lo = chunk * kChunk;
    if (lo >= limit_) return false;
    hi = std::min(limit_, lo + kChunk);
    // Slots are claimed in order and every claimed one is finished: the slots done are 0..max.
    std::uint64_t cur = slots_done_.load();
    while (cur < slot + 1 && !slots_done_.compare_exchange_weak(cur, slot + 1)) {}
    return true;
  }

  // The record's cells, named, (fi * M + mi) * 2 + precision, as the workers' cells.
  void record_cells(std::vector<SummaryCell>& cells) const {
    cells.resize(ncells_);
    for (std::size_t fi = 0; fi < fams_.size(); ++fi)
      for (std::size_t mi = 0; mi < M_; ++mi)
        for (int p = 0; p < 2; ++p) {
          SummaryCell& cell = cells[(fi * M_ + mi) * 2 + std::size_t(p)];
          cell.method = methods_[mi]->info.name;
          cell.precision = p == 0 ? "f32" : "f64";
          cell.family = family_names(G::kP)[std::size_t(fams_[fi])];
        }
  }

  struct Local {
    WorkerCounts* counts = nullptr;
    FindingsSet* found = nullptr;
    std::vector<RowBuffer> buf;  // --all-findings: one buffer per (method, precision)
    RowFormatter<G> fmt;
    std::uint64_t findings = 0;
  };

  void work(int w, WorkerCounts& counts, FindingsSet& found) {
    oracle::reset_stats();
    found.resize(fams_.size(), M_);
    auto Lp = std::make_unique<Local>();  // ~12 KB of prefixes: not on the thread's stack
    Local& L = *Lp;
    L.counts = &counts;
    L.found = &found;
    if (opt_.all_findings) L.buf.resize(M_ * 2);
    std::uint64_t lo, hi, checks = 0;
    auto& done = done_[std::size_t(w)].v;
    auto cases = std::make_unique<Case[]>(kLanes);
    auto lanes = std::make_unique<Lanes>();
    // Stops only between chunks: a claimed chunk is always finished (see claim()).
    while (!stop_.load(std::memory_order_relaxed) && claim(lo, hi)) {
      for (std::uint64_t k0 = lo; k0 < hi; k0 += kLanes) {
        // Eight cases at a time: generated, then the methods with a lanes twin answer all their
        // (case, member) pairs eight side by side; then each case is checked in index order.
        const int n = int(std::min<std::uint64_t>(kLanes, hi - k0));
        std::size_t fi[kLanes];  // case k is of family k mod F
        fi[0] = std::size_t(k0 % fams_.size());
        for (int i = 1; i < n; ++i) fi[i] = fi[i - 1] + 1 == fams_.size() ? 0 : fi[i - 1] + 1;
        for (int i = 0; i < n; ++i) generate(fams_[fi[i]], opt_.seed, k0 + std::uint64_t(i), cases[i]);
        answer_lanes(cases.get(), n, *lanes);
        for (int i = 0; i < n; ++i) checks += one_case(k0 + std::uint64_t(i), fi[i], cases[i], L, *lanes, i);
        done.store(done.load(std::memory_order_relaxed) + std::uint64_t(n), std::memory_order_relaxed);
      }
      checks_[std::size_t(w)].v.store(checks, std::memory_order_relaxed);
      flush(L);
      share(found);
    }
    flush(L);
    share(found);
    const auto st = oracle::stats();
    oracle_calls_ += st.calls;
    oracle_fallbacks_ += st.fallbacks;
    {
      std::lock_guard<std::mutex> lock(done_mu_);
      finished_.fetch_add(1);
    }
    done_cv_.notify_all();
  }

  void write_out(RowBuffer& b, std::size_t file) {
    if (b.size == 0) return;
    {
      std::lock_guard<std::mutex> lock(files_[file]->mu);
      if (const int e = write_all(files_[file]->fd, b.data.get(), b.size)) {
        int zero = 0;
        write_errno_.compare_exchange_strong(zero, e);
        stop_.store(true);  // a full disk stops the run: nothing more could be written
      }
    }
    b.size = 0;
  }

  // The worker's offers since its last share, offered to the run's set (one set for all workers,
  // so memory does not grow with their number); the worker then takes the run's bounds of the
  // selections it offered to (and of all every kFullBounds shares), which keeps what it gathers
  // until the next share to the offers that could still be selected.
  // A worker does not wait for another's share: while the run's set is busy it keeps its offers
  // for its next share (up to kMaxPending, then it waits); what a worker's last share kept is
  // shared after the join (`joined`).
  void share(FindingsSet& mine, bool joined = false) {
    if (opt_.all_findings) return;
    constexpr unsigned kFullBounds = 16;
    constexpr std::size_t kMaxPending = std::size_t(1) << 12;
    std::unique_lock<std::mutex> lock(reps_mu_, std::defer_lock);
    if (joined) {
      lock.lock();
    } else if (shares_busy.load(std::memory_order_relaxed) || !lock.try_lock()) {
      if (mine.pending.size() < kMaxPending) return;
      lock.lock();
    }
    for (const PendingRep& e : mine.pending) {
      const std::size_t i = e.sel / kKinds;
      const int kind = int(e.sel % kKinds);
      Selection& s = reps_.cells[i].kinds[kind];
      if (e.first) s.offer(e.r, nf_, ns_, prio_->key(e.sel));
      else s.offer_sample(e.r, e.prio, ns_);  // beyond the first then, so beyond them now
    }
    for (std::size_t i = 0; i < mine.cells.size(); ++i) {
      CellFindings& cf = mine.cells[i];
      if (cf.has_worst) reps_.cells[i].offer_worst(cf.worst);
      cf.has_worst = false;
    }
    if (!mine.bounds.empty()) {
      auto bounds_of = [&](std::size_t sel) { return reps_.cells[sel / kKinds].kinds[sel % kKinds].bounds(); };
      if (++shares_ % kFullBounds == 0) {
        for (std::size_t sel = 0; sel < mine.bounds.size(); ++sel) mine.bounds[sel] = bounds_of(sel);
      } else {
        mine.bounds_share.resize(mine.bounds.size(), 0);
        for (const PendingRep& e : mine.pending)  // once per selection offered to (most are offered many)
          if (mine.bounds_share[e.sel] != shares_) {
            mine.bounds_share[e.sel] = shares_;
            mine.bounds[e.sel] = bounds_of(e.sel);
          }
      }
    }
    mine.pending.clear();
  }

  void flush(Local& L) {
    for (std::size_t i = 0; i < L.buf.size(); ++i) write_out(L.buf[i], i);
    findings_ += L.findings;
    L.findings = 0;
  }

  // Inlined where a finding is found (a campaign emits millions: a call spilled its 13
  // arguments); the --all-findings rows are formatted out of line.
  [[gnu::always_inline]] void emit(Local& L, std::size_t fi, std::size_t slot, const Case& c, int fam,
                                   std::uint64_t k, int member, int kind, Class cls, bool hit, double t,
                                   std::uint64_t ulps, bool f32) {
    ++L.findings;
    if (opt_.all_findings) return emit_row(L, slot, c, fam, k, member, kind, cls, hit, t, ulps, f32);
    Rep r;
    r.k = k;
    r.member = std::int8_t(member);
    r.cls = cls;
    r.hit = hit;
    r.t = t;
    r.ulps = std::uint32_t(ulps);
    const std::size_t sel = (fi * M_ * 2 + slot) * kKinds + std::size_t(kind);
    L.found->offer_pending(r, sel, nf_, ns_, prio_->key(sel));
  }
  [[gnu::noinline]] void emit_row(Local& L, std::size_t slot, const Case& c, int fam, std::uint64_t k, int member,
                                  int kind, Class cls, bool hit, double t, std::uint64_t ulps, bool f32) {
    RowBuffer& out = L.buf[slot];
    if (out.size + kMaxRow + io::kHexScratch > kBufBytes) write_out(out, slot);
    char* p = out.data.get() + out.size;
    p = L.fmt.row(p, c, fam, k, member, kind, cls, hit, t, ulps, f32);
    out.size = std::size_t(p - out.data.get());
  }

  // The answers of every method (float, double) for every (case, member) pair of the batch
  // cs[0..n): from the lanes twins, the pairs packed eight at a time in order (a group's members
  // beside the other cases' shapes, so that no lane of a pack idles while a case remains), each
  // twin writing its t in place; from the registry functions for the methods without one. Case
  // i's member j is pair first[i] + j: t[mi][pair], t64[mi][pair], and hits[pair], the (method,
  // precision) slots that hit it as one bit set (bit p * M + mi, p = 0 for float), so that a
  // member's checks start from one word.
  static constexpr std::size_t kSlots = std::size_t(kLanes) * kMaxGroup;
  static constexpr std::size_t kMaxMethods = 32;  // 2 M slot bits in a word
  struct Lanes {
    int first[kLanes];
    std::uint64_t hits[kSlots];
    float t[kMaxMethods][kSlots];
    double t64[kMaxMethods][kSlots];
  };
  void answer_lanes(const Case* cs, int n, Lanes& out) const {
    int at = 0;
    for (int i = 0; i < n; ++i) {
      out.first[i] = at;
      at += G::count(cs[i]);
    }
    std::fill_n(out.hits, at, std::uint64_t(0));
    if (any_lanes_) {
      int q = 0;
      at = 0;  // pairs in the pack; the pack's first pair
      Pairs8<typename G::Shape> pairs;  // built once for every method's kernel
      auto run = [&] {
        end_pairs(pairs, q);
        std::uint64_t h[kLanes] = {};  // the pack's hits, lane by lane
        // The kernels' hit masks of eight methods (byte r: method 8 g + r, bit i: lane i),
        // transposed (byte i: lane i), into the lanes' words at bit `at0` + 8 g.
        auto take = [&h](std::uint64_t rows, std::size_t at0) {
          const std::uint64_t cols = transpose8x8(rows);
          for (int i = 0; i < kLanes; ++i) h[i] |= (cols >> (8 * i) & 0xffu) << at0;
        };
        for (std::size_t g = 0; g < M_; g += 8) {
          std::uint64_t rows32 = 0, rows64 = 0;
          for (std::size_t mi = g; mi < std::min(M_, g + 8); ++mi) {
            unsigned m;
            if (lanes_[mi]) {
              lanes_[mi](pairs, q, m, &out.t[mi][at]);
              rows32 |= std::uint64_t(m) << (8 * (mi - g));
            }
            if (lanes64_[mi]) {
              lanes64_[mi](pairs, q, m, &out.t64[mi][at]);
              rows64 |= std::uint64_t(m) << (8 * (mi - g));
            }
          }
          take(rows32, g);
          take(rows64, M_ + g);
        }
        std::copy_n(h, q, out.hits + at);
        at += q;
        q = 0;
      };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < G::count(cs[i]); ++j) {
          set_pair(pairs, q, cs[i].ray, G::member(cs[i], j));
          if (++q == kLanes) run();
        }
      if (q > 0) run();
    }
    if (!all_lanes_) {
      for (int i = 0; i < n; ++i) {
        const Case& c = cs[i];
        const Ray<double> r64 = widen(c.ray);
        const typename G::Prep prep = G::prepare(c, r64);
        for (int j = 0; j < G::count(c); ++j) {
          const int ls = out.first[i] + j;
          const typename G::Shape64 s64 = G::wide(c, j);
          for (std::size_t mi = 0; mi < M_; ++mi) {
            if (!lanes_[mi]) {
              const Outcome o = G::f32(*methods_[mi], rows_[mi], prep, c, j);
              out.t[mi][ls] = float(o.t);  // a float's t: exact
              out.hits[ls] |= std::uint64_t(o.hit) << mi;
            }
            if (!lanes64_[mi]) {
              const Outcome o = G::f64(*methods_[mi], rows_[mi], prep, s64, r64);
              out.t64[mi][ls] = o.t;
              out.hits[ls] |= std::uint64_t(o.hit) << (M_ + mi);
            }
          }
        }
      }
    }
  }

  // One case index k of family index fi (generated into c; case `lane` of the batch's `lanes`):
  // returns the number of (ray, shape) checks made. Member by member, its slots (float methods,
  // then double ones) from one word of hits: the common outcomes are counted here (a right or
  // admissible answer with nothing to record but, for an interior hit, a small ULP count that is
  // no new maximum and no t_error); everything else (any finding, a new maximum, the histogram's
  // tail) goes to check_rest, in the order of a loop over members and slots.
  int one_case(std::uint64_t k, std::size_t fi, const Case& c, Local& L, const Lanes& lanes, int lane) {
    const int fam = fams_[fi];
    const int n = G::count(c);
    const bool group = group_[fi];
    const std::size_t cell0 = fi * M_ * 2;
    FamilyTally& ft = L.counts->fams[fi];
    Class cls[kMaxGroup];  // for all-findings leak rows
    bool union_hit = false;
    std::uint64_t hit_any = 0;  // the slots that hit a member
    const TRange range{double(c.ray.tmin), double(c.ray.tmax)};
    const int first = lanes.first[lane];
    ft.checks += std::uint64_t(n);
    for (int j = 0; j < n; ++j) {
      const Answer a = G::ask(c, j);
      cls[j] = a.cls;
      union_hit = union_hit || a.hit();
      if (a.cls == Class::boundary) ++ft.boundary;
      const int ls = first + j;
      const std::uint64_t hits = lanes.hits[ls];
      hit_any |= hits;
      const std::uint64_t hit_bad = hits & hit_bad_[int(a.cls)];
      std::uint64_t bad = hit_bad | (~hits & miss_bad_[int(a.cls)]);
      for (std::uint64_t m = hits & ~hit_bad; m; m &= m - 1) {  // hits of a right or admissible verdict
        const std::size_t b = std::size_t(std::countr_zero(m));
        const std::size_t p = b >= M_ ? 1 : 0, mi = b - p * M_;
        const double t = p == 0 ? double(lanes.t[mi][ls]) : lanes.t64[mi][ls];
        if (!(t >= range.lo && t <= range.hi && std::isfinite(t))) {
          bad |= std::uint64_t(1) << b;
        } else if (a.cls == Class::interior) {
          const std::uint64_t ulps = ulp_distance(float(t), a.t32);  // a double t rounded to float first
          Tally& tl = L.counts->cells[cell0 + mi * 2 + p];
          if (ulps < std::uint64_t(kLowBins) && ulps < tl.max_plus1 && ulps <= opt_.t_error_ulps) {
            ++tl.n.compared;
            ++tl.low[ulps];
          } else {
            bad |= std::uint64_t(1) << b;
          }
        }
      }
      if (bad == 0) continue;
      const Checked x{&c, a.cls, a.t32, range, fi, k, fam, group ? j : -1};
      for (; bad; bad &= bad - 1) {
        const std::size_t b = std::size_t(std::countr_zero(bad));
        const std::size_t p = b >= M_ ? 1 : 0, mi = b - p * M_, slot = mi * 2 + p;
        const Outcome o{((hits >> b) & 1u) != 0, p == 0 ? double(lanes.t[mi][ls]) : lanes.t64[mi][ls]};
        // the rule `isect report suites` and the fuzz targets use
        check_rest(x, L, slot, cell0 + slot, verdict(o.hit, a.cls, contract_[mi]), o);
      }
    }
    if (group) {
      const GroupVerdict counted = group_verdict(union_hit, false);
      if (counted.counted) ++ft.groups;  // every method's cell counts the group
      for (std::size_t slot = 0; slot < M_ * 2; ++slot) {
        const GroupVerdict gv = group_verdict(union_hit, ((hit_any >> (slot % 2 * M_ + slot / 2)) & 1u) != 0);
        if (!gv.counted) break;
        if (gv.leak) {
          ++L.counts->cells[cell0 + slot].n.leaks;
          if (opt_.all_findings) {
            for (int j = 0; j < n; ++j) emit(L, fi, slot, c, fam, k, j, kLeak, cls[j], false, 0, 0, slot % 2 == 0);
          } else {
            emit(L, fi, slot, c, fam, k, -1, kLeak, Class::miss, false, 0, 0, slot % 2 == 0);
          }
        }
      }
    }
    return n;
  }

  // What every check of one (case, member) shares.
  struct TRange { double lo, hi; };  // the ray's [tmin, tmax]
  struct Checked {
    const Case* c;
    Class cls;  // the oracle's class and t of the member
    float t32;
    TRange range;
    std::size_t fi;
    std::uint64_t k;
    int fam, member;
  };

  // A check that one_case did not count inline: findings, a new maximum, the histogram's tail.
  [[gnu::noinline]] void check_rest(const Checked& x, Local& L, std::size_t slot, std::size_t cell, Verdict v,
                                    const Outcome& o) {
    Tally& tl = L.counts->cells[cell];
    CellCounters& s = tl.n;
    const Case& c = *x.c;
    const std::size_t fi = x.fi;
    const std::uint64_t k = x.k;
    const int fam = x.fam, member = x.member;
    const bool f32 = slot % 2 == 0;
    bool t_ok = true;
    if (o.hit) {
      if (std::isnan(o.t)) {
        ++s.nan_t;
        emit(L, fi, slot, c, fam, k, member, kNanT, x.cls, true, o.t, 0, f32);
        t_ok = false;
      } else if (!(o.t >= x.range.lo && o.t <= x.range.hi) || !std::isfinite(o.t)) {
        // A hit's t must be finite and inside [tmin, tmax] (types.hpp).
        ++s.out_of_range;
        emit(L, fi, slot, c, fam, k, member, kOutOfRange, x.cls, true, o.t, 0, f32);
        t_ok = false;
      }
    }
    switch (v) {
      case Verdict::false_miss:
        ++s.false_miss;
        emit(L, fi, slot, c, fam, k, member, kFalseMiss, x.cls, false, o.t, 0, f32);
        break;
      case Verdict::false_hit:  // a miss hit, or invalid input hit by a kNoNaN method (class `invalid`)
        ++s.false_hit;
        emit(L, fi, slot, c, fam, k, member, kFalseHit, x.cls, true, o.t, 0, f32);
        break;
      case Verdict::boundary_miss:
        ++s.conservative_miss;
        break;
      case Verdict::right:
      case Verdict::either:
        if (x.cls == Class::interior && o.hit && t_ok) {
          const float t = float(o.t);  // a double t rounded to float first
          const std::uint64_t ulps = ulp_distance(t, x.t32);
          ++s.compared;
          L.counts->add_ulps(cell, ulps);
          if (ulps >= std::uint64_t(kLowBins)) s.bits_sum += bits_fixed(ulps);  // the low bins' at the merge
          if (ulps >= tl.max_plus1) {  // a new maximum, or the cell's first comparison
            tl.max_plus1 = ulps + 1;
            if (!opt_.all_findings) {
              Rep r;
              r.k = k; r.member = std::int8_t(member); r.cls = x.cls; r.hit = true; r.t = o.t; r.ulps = std::uint32_t(ulps);
              L.found->at(fi, slot / 2, int(slot % 2)).offer_worst(r);
            }
          }
          if (ulps > opt_.t_error_ulps) {
            ++s.t_error;
            emit(L, fi, slot, c, fam, k, member, kTError, x.cls, true, o.t, ulps, f32);
          }
        }
        break;
    }
  }

 public:
  void set_priority(const Priority* p) { prio_ = p; }

 private:
  const CampaignOptions& opt_;
  std::vector<int> fams_;
  std::vector<const Method*> methods_;
  std::vector<int> rows_;              // per method: its prepared twin (G::prepared_row), or -1
  std::vector<unsigned> contract_;     // per method: its contract flags
  std::vector<LanesFn<typename G::Shape>> lanes_;  // per method: its eight-case float twin, or nullptr
  std::vector<LanesFn64<typename G::Shape>> lanes64_;  // per method: its eight-case double twin, or nullptr
  // Per exact class: the slots (bit p * M + mi) where a hit, a miss, is a finding (verdict()).
  std::uint64_t hit_bad_[kClassCount] = {}, miss_bad_[kClassCount] = {};
  std::vector<char> group_;            // per family index: a group family
  bool any_lanes_ = false, all_lanes_ = true;
  std::size_t M_ = 0, ncells_ = 0, nf_ = 0, ns_ = 0;
  std::uint64_t limit_ = 0;
  std::atomic<std::uint64_t> next_slot_{0}, slots_done_{0};
  std::atomic<bool> stop_{false};
  std::atomic<int> write_errno_{0};
  std::atomic<int> finished_{0};
  std::mutex done_mu_;
  std::condition_variable done_cv_;
  std::atomic<std::uint64_t> findings_{0}, oracle_calls_{0}, oracle_fallbacks_{0};
  std::unique_ptr<Uint64Counter[]> done_, checks_;
  std::vector<std::unique_ptr<FindingsFile>> files_;
  const Campaign* base_ = nullptr;
  FindingsSet reps_;  // the run's representatives (and a resumed run's earlier ones)
  std::mutex reps_mu_;
  unsigned shares_ = 0;  // under reps_mu_
  const Priority* prio_ = nullptr;
};

template <class G> std::vector<int> family_indices(const std::vector<std::string>& names_in) {
  const auto& names = family_names(G::kP);
  std::vector<int> fams;
  if (names_in.empty()) {
    for (std::size_t i = 0; i < names.size(); ++i) fams.push_back(int(i));
  } else {
    for (const auto& f : names_in) {
      const int i = family_index(G::kP, f);
      if (i < 0) throw std::invalid_argument("unknown " + std::string(primitive_name(G::kP)) + " family '" + f + "'");
      if (std::find(fams.begin(), fams.end(), i) == fams.end()) fams.push_back(i);
    }
  }
  return fams;
}

template <class G> std::vector<const typename G::Method*> method_rows(const std::vector<std::string>& names) {
  std::vector<const typename G::Method*> methods;
  static const auto all = G::methods();
  if (names.empty()) {
    for (const auto& m : all) methods.push_back(&m);
  } else {
    for (const auto& name : names) {
      const auto* m = all.find(name);
      if (!m) throw std::invalid_argument("unknown " + std::string(primitive_name(G::kP)) + " method '" + name + "'");
      if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
    }
  }
  if (methods.size() > 32) throw std::invalid_argument("at most 32 methods per campaign");
  return methods;
}

// A record's findings read back into selections with the cap of `per_cell` (merge, resume).
template <class G>
void collect(const std::string& dir, const Campaign& c, const std::vector<int>& fams, FindingsSet& into,
             std::uint64_t per_cell, const Priority& prio) {
  const std::size_t nf = first_share(per_cell), ns = std::size_t(per_cell) - nf;
  read_findings<G>(dir, c, fams, [&](std::size_t fi, std::size_t mi, int p, int kind, Rep r) {
    CellFindings& cf = into.at(fi, mi, p);
    if (kind == kWorstT) {
      cf.offer_worst(r);
      return;
    }
    cf.kinds[kind].offer(r, nf, ns, prio.key(fi, mi, p, kind));
  });
}

// Resuming and merging regenerate cases from (seed, index): only the generators' revision that
// made a record's cases can continue or check it (another revision gives other cases).
void require_this_revision(const Campaign& c, const std::string& what) {
  if (c.generator_revision != kGeneratorRevision)
    throw std::invalid_argument(what + ": its cases were made by generator revision " +
                                std::to_string(c.generator_revision) + ", this isect generates revision " +
                                std::to_string(kGeneratorRevision) + " (other cases for the same seed): run the "
                                "campaign again with this isect, or use the isect that made it");
}

template <class G> Campaign run_with(const CampaignOptions& opt_in) {
  CampaignOptions opt = opt_in;
  OutputDir out(opt.out_dir, opt.out_mode, "--out");
  Campaign base;
  FindingsSet reps;
  if (opt.out_mode == OutMode::resume) {
    base = read_campaign_json((fs::path(opt.out_dir) / "campaign.json").string());
    if (base.primitive != G::kP)
      throw std::invalid_argument("--resume: " + opt.out_dir + " holds a " + primitive_name(base.primitive) + " campaign");
    if (!base.interrupted) throw std::invalid_argument("--resume: the campaign in " + opt.out_dir + " is complete");
    if (base.cases_requested == 0)
      throw std::invalid_argument("--resume: a --time campaign has no fixed set of cases to complete");
    if (base.shards_done.size() != 1) throw std::invalid_argument("--resume: " + opt.out_dir + " is a merged record");
    require_this_revision(base, "--resume: " + opt.out_dir);
    // The campaign is the record's: its seed, families, methods, cases, shard and findings mode.
    opt.seed = base.seed;
    opt.families = base.families;
    opt.methods = base.methods;
    opt.cases = base.cases_requested;
    opt.seconds = 0;
    opt.shards = base.shards;
    opt.shard = base.shards_done[0];
    opt.t_error_ulps = base.t_error_ulps;
    opt.all_findings = base.all_findings;
    if (!base.all_findings) opt.findings_per_cell = base.findings_per_cell;
  }
  const std::vector<int> fams = family_indices<G>(opt.families);
  auto methods = method_rows<G>(opt.methods);
  std::vector<std::string> fam_names, method_names;
  for (int f : fams) fam_names.push_back(family_names(G::kP)[std::size_t(f)]);
  for (auto* m : methods) method_names.push_back(m->info.name);
  const Priority prio(opt.seed, fam_names, method_names);
  Runner<G> runner(opt, fams, std::move(methods));
  runner.set_priority(&prio);
  if (opt.out_mode == OutMode::resume) {
    if (!base.all_findings) {
      reps.resize(fams.size(), method_names.size());
      collect<G>(opt.out_dir, base, fams, reps, base.findings_per_cell, prio);
    } else {
      read_findings<G>(opt.out_dir, base, fams, [](std::size_t, std::size_t, int, int, const Rep&) {});
    }
    runner.resume_from(base, std::move(reps));
  }
  return runner.run(out);
}

// ---- merge --------------------------------------------------------------------------------------
template <class G>
Campaign merge_with(const std::vector<Campaign>& in, const std::vector<std::string>& dirs, Campaign m,
                    const std::string& out_dir, OutputDir& out) {
  const std::vector<int> fams = family_indices<G>(m.families);
  const Priority prio(m.seed, m.families, m.methods);
  if (!m.all_findings) {
    FindingsSet reps;
    reps.resize(fams.size(), m.methods.size());
    for (std::size_t i = 0; i < in.size(); ++i) collect<G>(dirs[i], in[i], fams, reps, m.findings_per_cell, prio);
    finalize(reps, m.findings_per_cell, prio);
    out.mark_incomplete("a merge is writing its files (or was killed while it did)");
    write_representatives<G>(out_dir, m, fams, reps, std::max(1, int(std::thread::hardware_concurrency())));
  } else {
    for (std::size_t i = 0; i < in.size(); ++i)  // every row checked before anything is written
      read_findings<G>(dirs[i], in[i], fams, [](std::size_t, std::size_t, int, int, const Rep&) {});
    out.mark_incomplete("a merge is writing its files (or was killed while it did)");
    const fs::path fdir = fs::path(out_dir) / "findings";
    fs::create_directories(fdir);
    for (const auto& method : m.methods)
      for (int p = 0; p < 2; ++p) {
        const std::string name = findings_name(method, p);
        const std::string path = (fdir / name).string();
        const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
        {
          std::ofstream o(tmp, std::ios::binary);
          o << header_line(G::kP);
          for (const auto& d : dirs) {  // streamed: these files can be large
            std::ifstream f(fs::path(d) / "findings" / name, std::ios::binary);
            std::string line;
            std::getline(f, line);  // the header
            while (std::getline(f, line)) o << line << '\n';
          }
          o.flush();
          if (!o) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw io::FileError("cannot write " + path + ": " + io::errno_text(errno));
          }
        }
        io::commit_temp(tmp, path);
      }
  }
  write_outputs(out_dir, m);
  out.clear_incomplete();
  return m;
}

}  // namespace

const std::vector<std::string>& finding_kinds() {
  static const std::vector<std::string> k(std::begin(kKindNames), std::end(kKindNames));
  return k;
}

Campaign run_campaign(const CampaignOptions& opt) {
  if (opt.out_dir.empty()) throw std::invalid_argument("no output directory");
  if (opt.shards < 1 || opt.shard < 1 || opt.shard > opt.shards) throw std::invalid_argument("bad shard");
  if (opt.seconds <= 0 && opt.cases == 0) throw std::invalid_argument("no cases to run");
  if (opt.threads < 0 || opt.threads > io::max_threads())
    throw std::invalid_argument("threads: at most " + std::to_string(io::max_threads()));
  switch (opt.primitive) {
    case Primitive::triangle: return run_with<TriangleGlue>(opt);
    case Primitive::box: return run_with<BoxGlue>(opt);
    case Primitive::sphere: return run_with<SphereGlue>(opt);
    case Primitive::patch: return run_with<PatchGlue>(opt);
  }
  return {};
}

Campaign merge_campaigns(const std::vector<std::string>& dirs, const std::string& out_dir, bool allow_partial,
                         OutMode mode) {
  if (dirs.empty()) throw std::invalid_argument("merge: no input directories");
  std::vector<Campaign> in;
  for (const auto& d : dirs) {
    require_complete_dir(d);
    in.push_back(read_campaign_json((fs::path(d) / "campaign.json").string()));
    require_this_revision(in.back(), "merge: " + d);
  }
  for (const auto& d : dirs)
    if (fs::exists(out_dir) && fs::equivalent(d, out_dir))
      throw std::invalid_argument("merge: the output directory must not be one of the inputs");
  Campaign m = in[0];
  std::set<int> shards(m.shards_done.begin(), m.shards_done.end());
  for (std::size_t i = 1; i < in.size(); ++i) {
    const Campaign& c = in[i];
    if (c.primitive != m.primitive || c.seed != m.seed || c.families != m.families ||
        c.methods != m.methods || c.t_error_ulps != m.t_error_ulps || c.shards != m.shards ||
        c.cases_requested != m.cases_requested || c.cells.size() != m.cells.size() ||
        c.all_findings != m.all_findings || c.findings_per_cell != m.findings_per_cell)
      throw std::invalid_argument("merge: " + dirs[i] + " is not a shard of the same campaign as " + dirs[0] +
                                  " (primitive, seed, families, methods, cases, shard count, threshold and "
                                  "findings mode must agree)");
    for (int s : c.shards_done)
      if (!shards.insert(s).second)
        throw std::invalid_argument("merge: shard " + std::to_string(s) + " appears twice");
    for (std::size_t k = 0; k < c.cells.size(); ++k) {
      if (c.cells[k].method != m.cells[k].method || c.cells[k].precision != m.cells[k].precision ||
          c.cells[k].family != m.cells[k].family)
        throw std::invalid_argument("merge: cell order differs in " + dirs[i]);
      m.cells[k].s.merge(c.cells[k].s);
    }
    m.cases += c.cases;
    m.checks += c.checks;
    // Shards run side by side: the merged wall time is the longest shard's.
    m.wall_seconds = std::max(m.wall_seconds, c.wall_seconds);
    m.interrupted = m.interrupted || c.interrupted;
    m.threads += c.threads;
    m.oracle_calls += c.oracle_calls;
    m.oracle_fallbacks += c.oracle_fallbacks;
  }
  m.shards_done.assign(shards.begin(), shards.end());
  m.slots_done = 0;  // per shard; the merged record's rows are checked against each input's
  if ((int(shards.size()) != m.shards || m.interrupted) && !allow_partial) {
    std::string missing;
    for (int s = 1; s <= m.shards; ++s)
      if (!shards.count(s)) missing += (missing.empty() ? "" : ",") + std::to_string(s);
    throw std::invalid_argument("merge: an incomplete campaign: " +
                                (missing.empty() ? std::string("some shards were interrupted")
                                                 : "shards " + missing + " of " + std::to_string(m.shards) + " missing") +
                                "; give --allow-partial to merge what there is (the record then says so)");
  }
  OutputDir out(out_dir, mode, "merge --out");
  switch (m.primitive) {
    case Primitive::triangle: return merge_with<TriangleGlue>(in, dirs, m, out_dir, out);
    case Primitive::box: return merge_with<BoxGlue>(in, dirs, m, out_dir, out);
    case Primitive::sphere: return merge_with<SphereGlue>(in, dirs, m, out_dir, out);
    case Primitive::patch: return merge_with<PatchGlue>(in, dirs, m, out_dir, out);
  }
  return m;
}

}  // namespace isect::fuzz

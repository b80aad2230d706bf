#include "offline/fit/vertex_fit_codec.h"

#include <cstring>
#include <string>
#include <type_traits>

#include "lfmformat/check.h"

namespace lfm {
namespace {

class Writer {
 public:
  explicit Writer(size_t capacity) { out_.reserve(capacity); }
  template <typename T>
  void value(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    out_.insert(out_.end(), p, p + sizeof v);
  }
  template <typename T>
  void array(const std::vector<T>& a) {
    value(uint64_t(a.size()));
    if (a.empty()) return;
    const auto* p = reinterpret_cast<const uint8_t*>(a.data());
    out_.insert(out_.end(), p, p + a.size() * sizeof(T));
  }
  std::vector<uint8_t> take() { return std::move(out_); }

 private:
  std::vector<uint8_t> out_;
};

class Reader {
 public:
  explicit Reader(const std::vector<uint8_t>& in) : in_(in) {}
  template <typename T>
  bool value(T* v) {
    if (in_.size() - at_ < sizeof *v) return false;
    std::memcpy(v, in_.data() + at_, sizeof *v);
    at_ += sizeof *v;
    return true;
  }
  template <typename T>
  bool array(std::vector<T>* a) {
    uint64_t n = 0;
    if (!value(&n) || n > (in_.size() - at_) / sizeof(T)) return false;
    a->resize(size_t(n));
    if (n > 0) std::memcpy(a->data(), in_.data() + at_, size_t(n) * sizeof(T));  // an empty vector's data() may be null
    at_ += size_t(n) * sizeof(T);
    return true;
  }
  bool done() const { return at_ == in_.size(); }
  size_t remaining() const { return in_.size() - at_; }
  size_t offset() const { return at_; }

 private:
  const std::vector<uint8_t>& in_;
  size_t at_ = 0;
};

void writeFit(const VertexFit& f, Writer* w) {
  w->value(int32_t(f.rows));
  w->value(int32_t(f.terms));
  w->array(f.base);
  w->array(f.u);
  w->array(f.v);
  w->array(f.energy);
  w->array(f.other_energy);
  w->value(f.entries);
  w->value(uint8_t(f.seen));
  w->value(int32_t(f.view_set));
  w->value(uint64_t(f.view_count));
  w->value(f.srgb_weight);
  w->value(uint64_t(f.alternatives.size()));
  for (const VertexFit::Factors& a : f.alternatives) {
    w->array(a.base);
    w->array(a.u);
    w->array(a.v);
  }
}

bool readFit(Reader* r, VertexFit* f) {
  int32_t rows = 0, terms = 0, view_set = 0;
  uint8_t seen = 0;
  uint64_t view_count = 0, alternatives = 0;
  if (!(r->value(&rows) && r->value(&terms) && r->array(&f->base) && r->array(&f->u) && r->array(&f->v) &&
        r->array(&f->energy) && r->array(&f->other_energy) && r->value(&f->entries) && r->value(&seen) &&
        r->value(&view_set) && r->value(&view_count) && r->value(&f->srgb_weight) && r->value(&alternatives)))
    return false;
  if (rows < 0 || terms < 0 || seen > 1 || view_set < int32_t(ViewSetKind::Empty) ||
      view_set > int32_t(ViewSetKind::Delaunay) || alternatives > r->remaining() / (3 * sizeof(uint64_t)))
    return false;
  f->rows = rows;
  f->terms = terms;
  f->seen = seen != 0;
  f->view_set = ViewSetKind(view_set);
  f->view_count = size_t(view_count);
  f->alternatives.resize(size_t(alternatives));
  for (VertexFit::Factors& a : f->alternatives) {
    if (!(r->array(&a.base) && r->array(&a.u) && r->array(&a.v))) return false;
  }
  return true;
}

template <typename T>
size_t arrayBytes(const std::vector<T>& a) {
  return sizeof(uint64_t) + a.size() * sizeof(T);
}

// writeFit's bytes for f, so that a share's buffer is allocated once (they run to gigabytes).
size_t fitBytes(const VertexFit& f) {
  size_t n = sizeof(uint32_t) + 2 * sizeof(int32_t) + arrayBytes(f.base) + arrayBytes(f.u) + arrayBytes(f.v) +
             arrayBytes(f.energy) + arrayBytes(f.other_energy) + sizeof f.entries + sizeof(uint8_t) + sizeof(int32_t) +
             sizeof(uint64_t) + sizeof f.srgb_weight + sizeof(uint64_t);
  for (const VertexFit::Factors& a : f.alternatives) n += arrayBytes(a.base) + arrayBytes(a.u) + arrayBytes(a.v);
  return n;
}

}  // namespace

std::vector<uint8_t> encodeVertexFits(const std::vector<VertexFit>& fits, uint32_t share, uint32_t shares) {
  size_t total = 0;
  for (size_t v = share; v < fits.size(); v += shares) total += fitBytes(fits[v]);
  Writer w(total);
  for (size_t v = share; v < fits.size(); v += shares) {
    w.value(uint32_t(v));
    writeFit(fits[v], &w);
  }
  std::vector<uint8_t> bytes = w.take();
  LFM_CHECK(bytes.size() == total);  // fitBytes and writeFit describe the same layout
  return bytes;
}

Status decodeVertexFits(const std::vector<uint8_t>& bytes, std::vector<VertexFit>* fits) {
  Reader r(bytes);
  while (!r.done()) {
    const size_t at = r.offset();
    uint32_t v = 0;
    VertexFit fit;
    if (!r.value(&v) || v >= fits->size() || !readFit(&r, &fit))
      return invalidData("vertex fits at byte " + std::to_string(at) + " of " + std::to_string(bytes.size()) +
                         ": truncated or malformed (vertex " + std::to_string(v) + " of " +
                         std::to_string(fits->size()) + ")");
    (*fits)[v] = std::move(fit);
  }
  return Status::ok();
}

}  // namespace lfm

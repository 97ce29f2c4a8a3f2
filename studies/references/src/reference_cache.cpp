#include <odeval/output/output.hpp>
#include <odeval/output/sha256.hpp>
#include <odeval/references/reference_cache.hpp>

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace odeval::references {

using output::sha256_bytes;
using output::sha256_hex;
using output::write_atomically;

namespace fs = std::filesystem;

namespace {

// Bumped whenever the layout below changes: an old file is then a miss.
constexpr std::string_view kMagic = "odeval reference cache entry, format 4\n";

// Little-endian fields, whatever the host's byte order.
class Writer {
 public:
  void u64(std::uint64_t x) {
    for (int i = 0; i < 8; ++i) out_ += static_cast<char>(x >> (8 * i));
  }
  void i64(std::int64_t x) { u64(static_cast<std::uint64_t>(x)); }
  void f64(Real x) { u64(std::bit_cast<std::uint64_t>(x)); }
  void text(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  [[nodiscard]] std::string& bytes() { return out_; }

 private:
  std::string out_;
};

// Reads what Writer wrote; throws std::runtime_error past the end.
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  std::uint64_t u64() {
    need(8);
    std::uint64_t x = 0;
    for (int i = 0; i < 8; ++i) x |= std::uint64_t{static_cast<unsigned char>(in_[pos_ + i])} << (8 * i);
    pos_ += 8;
    return x;
  }
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  Real f64() { return std::bit_cast<Real>(u64()); }
  std::string text() {
    const std::uint64_t n = u64();
    need(n);
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  // A count of items of at least `bytes_each` bytes that must fit in the rest.
  std::uint64_t count(std::uint64_t bytes_each) {
    const std::uint64_t n = u64();
    if (n > (in_.size() - pos_) / bytes_each) throw std::runtime_error("a count past the end of the data");
    return n;
  }
  [[nodiscard]] bool at_end() const { return pos_ == in_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > in_.size() - pos_) throw std::runtime_error("truncated");
  }
  std::string_view in_;
  std::size_t pos_ = 0;
};

void write_statistics(Writer& w, const SolverStatistics& s) {
  for (long x : {s.steps, s.rhs_evaluations, s.jacobian_evaluations, s.linear_setups, s.error_test_failures,
                 s.nonlinear_iterations, s.nonlinear_failures, s.linear_iterations, s.jacobian_vector_products,
                 s.jacobian_storage}) {
    w.i64(x);
  }
  w.i64(s.linear_solves);
  for (double x : {s.rhs_evaluation_seconds, s.jacobian_evaluation_seconds, s.linear_setup_seconds,
                   s.linear_solve_seconds, s.linear_algebra_seconds}) {
    w.f64(x);
  }
}

SolverStatistics read_statistics(Reader& r) {
  SolverStatistics s;
  for (long* x : {&s.steps, &s.rhs_evaluations, &s.jacobian_evaluations, &s.linear_setups, &s.error_test_failures,
                  &s.nonlinear_iterations, &s.nonlinear_failures, &s.linear_iterations, &s.jacobian_vector_products,
                  &s.jacobian_storage}) {
    *x = static_cast<long>(r.i64());
  }
  s.linear_solves = static_cast<long>(r.i64());
  for (double* x : {&s.rhs_evaluation_seconds, &s.jacobian_evaluation_seconds, &s.linear_setup_seconds,
                    &s.linear_solve_seconds, &s.linear_algebra_seconds}) {
    *x = r.f64();
  }
  return s;
}

std::string payload_of(const std::string& key_text, const ProblemReference& ref) {
  Writer w;
  w.text(key_text);
  w.text(ref.name);
  w.text(ref.settings);
  w.text(ref.failure);
  w.f64(ref.relative_tolerance);
  w.f64(ref.absolute_tolerance);
  w.f64(ref.error.position);
  w.f64(ref.error.velocity);
  w.text(ref.error.method);
  w.f64(ref.error.seconds);
  w.f64(ref.solve_seconds);
  write_statistics(w, ref.statistics);
  w.u64(ref.times.size());
  for (Real t : ref.times) w.f64(t);
  w.u64(ref.states.size());
  for (const State& s : ref.states) {
    w.u64(static_cast<std::uint64_t>(s.size()));
    for (Index k = 0; k < s.data().size(); ++k) w.f64(s.data()[k]);
  }
  return std::move(w.bytes());
}

// Throws std::runtime_error saying what is wrong.
ProblemReference parse_payload(std::string_view payload, const std::string& key_text) {
  Reader r(payload);
  if (r.text() != key_text) throw std::runtime_error("it holds another key (a hash collision or a foreign file)");
  ProblemReference ref;
  ref.name = r.text();
  ref.settings = r.text();
  ref.failure = r.text();
  ref.relative_tolerance = r.f64();
  ref.absolute_tolerance = r.f64();
  ref.error.position = r.f64();
  ref.error.velocity = r.f64();
  ref.error.method = r.text();
  ref.error.seconds = r.f64();
  ref.solve_seconds = r.f64();
  ref.statistics = read_statistics(r);
  ref.times.resize(r.count(8));
  for (Real& t : ref.times) t = r.f64();
  ref.states.resize(r.count(8));
  for (State& s : ref.states) {
    const std::uint64_t particles = r.count(48);
    s = State(static_cast<Index>(particles));
    for (Index k = 0; k < s.data().size(); ++k) s.data()[k] = r.f64();
  }
  if (!r.at_end()) throw std::runtime_error("unexpected bytes after the entry");
  if (ref.ok() && ref.states.size() != ref.times.size()) {
    throw std::runtime_error("states and output times differ in number");
  }
  return ref;
}

}  // namespace

ReferenceCache::ReferenceCache(fs::path dir) : dir_(std::move(dir)) {}

fs::path ReferenceCache::entry_path(const std::string& key_text) const {
  return dir_ / "references" / (sha256_hex(key_text) + ".ref");
}

std::optional<ProblemReference> ReferenceCache::load(const std::string& key_text, std::ostream& warnings) const {
  const fs::path path = entry_path(key_text);
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;  // no entry: an ordinary miss
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    if (in.bad()) throw std::runtime_error("cannot read it");
    if (file.compare(0, kMagic.size(), kMagic) != 0) throw std::runtime_error("not an odeval cache entry of format 4");
    std::string_view rest = std::string_view(file).substr(kMagic.size());
    Reader header(rest.substr(0, std::min<std::size_t>(8, rest.size())));
    const std::uint64_t size = header.u64();
    if (rest.size() != 8 + size + 32) throw std::runtime_error("truncated or overlong");
    const std::string_view payload = rest.substr(8, size);
    if (sha256_bytes(payload) != rest.substr(8 + size)) throw std::runtime_error("checksum mismatch (corrupt)");
    return parse_payload(payload, key_text);
  } catch (const std::runtime_error& e) {
    std::ostringstream line;
    line << "odeval: warning: reference cache entry " << path.string() << ": " << e.what()
         << "; recomputing the reference\n";
    warnings << line.str() << std::flush;
    return std::nullopt;
  }
}

bool ReferenceCache::store(const std::string& key_text, const ProblemReference& reference,
                           std::ostream& warnings) const {
  const fs::path path = entry_path(key_text);
  const std::string payload = payload_of(key_text, reference);
  Writer frame;
  frame.bytes() = kMagic;
  frame.u64(payload.size());
  std::string content = std::move(frame.bytes());
  content += payload;
  content += sha256_bytes(payload);
  try {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw std::runtime_error("cannot create " + path.parent_path().string() + " (" + ec.message() + ")");
    write_atomically(path, content);
    return true;
  } catch (const std::runtime_error& e) {
    std::ostringstream line;
    line << "odeval: warning: reference cache: " << e.what() << "; the reference is not cached\n";
    warnings << line.str() << std::flush;
    return false;
  }
}

std::optional<fs::path> default_reference_cache_dir(const char* xdg_cache_home, const char* home) {
  if (xdg_cache_home && *xdg_cache_home && fs::path(xdg_cache_home).is_absolute()) {
    return fs::path(xdg_cache_home) / "odeval";
  }
  if (home && *home && fs::path(home).is_absolute()) return fs::path(home) / ".cache" / "odeval";
  return std::nullopt;
}

}  // namespace odeval::references

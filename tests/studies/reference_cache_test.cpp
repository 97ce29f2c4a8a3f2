// The reference cache: its hash, its key, its files (round trip bit for bit,
// misses, corrupt and foreign entries) and the source that counts solves.
#include <odeval/output/sha256.hpp>
#include <odeval/problems/catalog.hpp>
#include <odeval/references/reference_cache.hpp>
#include <odeval/references/reference_key.hpp>
#include <odeval/references/reference_source.hpp>

#include <gtest/gtest.h>

#include <unistd.h>
#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace odeval {

using output::sha256_hex;
using references::BuildIdentity;
using references::default_reference_cache_dir;
using references::output_times;
using references::ProblemReference;
using references::reference_key_text;
using references::ReferenceCache;
using references::ReferenceRequest;
using references::ReferenceSource;
using references::solve_problem_reference;
namespace {

namespace fs = std::filesystem;

// A fresh, empty folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("odeval-cache-test-" + std::to_string(::getpid()) + "-" + info->test_suite_name() + "-" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

BuildIdentity test_build() { return {"v1.0-0-gabcdef012345", "", "SUNDIALS 6.4.1, GSL 2.7.1, Eigen 3.4.0", "gcc"}; }

std::vector<Real> spring_times(const Problem& p) { return output_times(p.t0, p.t0 + 3, 0.25); }

std::string key_of(const Problem& p, const std::vector<Real>& times, const ReferenceRequest& request,
                   const BuildIdentity& build = test_build()) {
  const auto key = reference_key_text(p, times, request, build);
  if (!key) throw std::logic_error("no key");
  return *key;
}

// Bit-for-bit equality, NaN included.
bool same_bits(Real a, Real b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void expect_identical(const ProblemReference& a, const ProblemReference& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.settings, b.settings);
  EXPECT_EQ(a.failure, b.failure);
  EXPECT_TRUE(same_bits(a.relative_tolerance, b.relative_tolerance));
  EXPECT_TRUE(same_bits(a.absolute_tolerance, b.absolute_tolerance));
  EXPECT_TRUE(same_bits(a.error.position, b.error.position)) << a.error.position << " vs " << b.error.position;
  EXPECT_TRUE(same_bits(a.error.velocity, b.error.velocity));
  EXPECT_EQ(a.error.method, b.error.method);
  EXPECT_TRUE(same_bits(a.error.seconds, b.error.seconds));
  EXPECT_TRUE(same_bits(a.solve_seconds, b.solve_seconds));
  EXPECT_EQ(a.statistics.steps, b.statistics.steps);
  EXPECT_EQ(a.statistics.rhs_evaluations, b.statistics.rhs_evaluations);
  EXPECT_EQ(a.statistics.jacobian_storage, b.statistics.jacobian_storage);
  ASSERT_EQ(a.times.size(), b.times.size());
  for (std::size_t k = 0; k < a.times.size(); ++k) EXPECT_TRUE(same_bits(a.times[k], b.times[k]));
  ASSERT_EQ(a.states.size(), b.states.size());
  for (std::size_t k = 0; k < a.states.size(); ++k) {
    ASSERT_EQ(a.states[k].size(), b.states[k].size());
    for (Index i = 0; i < a.states[k].data().size(); ++i) {
      EXPECT_TRUE(same_bits(a.states[k].data()[i], b.states[k].data()[i])) << "state " << k << ", component " << i;
    }
  }
}

TEST(Sha256, MatchesTheFipsExamples) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // A million bytes: the whole message at once, across many blocks.
  EXPECT_EQ(sha256_hex(std::string(1'000'000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(ReferenceKey, ChangesWithTheRevisionTheChangeAndTheLibraries) {
  const Problem p = make_problem("spring");
  const auto times = spring_times(p);
  const std::string base = key_of(p, times, {"gsl-rk8pd"});
  BuildIdentity other = test_build();
  other.revision = "v1.0-1-g0123456789ab";
  EXPECT_NE(key_of(p, times, {"gsl-rk8pd"}, other), base);
  other = test_build();
  other.revision += "-dirty";
  other.tree_hash = std::string(64, 'a');
  const std::string dirty_a = key_of(p, times, {"gsl-rk8pd"}, other);
  other.tree_hash = std::string(64, 'b');
  EXPECT_NE(key_of(p, times, {"gsl-rk8pd"}, other), dirty_a);  // another uncommitted change
  other = test_build();
  other.libraries = "SUNDIALS 6.5.0, GSL 2.7.1, Eigen 3.4.0";
  EXPECT_NE(key_of(p, times, {"gsl-rk8pd"}, other), base);
  EXPECT_EQ(key_of(p, times, {"gsl-rk8pd"}), base);  // and is deterministic
}

TEST(ReferenceKey, ChangesWithTheProblemTheTimesAndTheSettings) {
  const Problem p = make_problem("spring");
  const auto times = spring_times(p);
  const std::string base = key_of(p, times, {"gsl-rk8pd"});
  Problem moved = p;
  const Index last = moved.initial.size() - 1;
  moved.initial.x()(0, last) = std::nextafter(moved.initial.x()(0, last), 1e9);  // one ulp
  EXPECT_NE(key_of(moved, times, {"gsl-rk8pd"}), base);
  Problem rescaled = p;
  rescaled.scales.velocity *= 2;  // the absolute tolerance on velocities
  EXPECT_NE(key_of(rescaled, times, {"gsl-rk8pd"}), base);
  auto later = times;
  later.back() = std::nextafter(later.back(), 1e9);
  EXPECT_NE(key_of(p, later, {"gsl-rk8pd"}), base);
  EXPECT_NE(key_of(p, times, {"cvode-adams"}), base);
  EXPECT_NE(key_of(p, times, {"gsl-rk8pd", true}), base);
  EXPECT_NE(key_of(p, times, {"gsl-rk8pd", false, 1000}), base);
  EXPECT_NE(key_of(p, times, {"gsl-rk8pd", false, 0, 1e-8}), base);
  EXPECT_NE(key_of(make_problem("cloth", {.cloth_size = 4}), times, {"gsl-rk8pd"}),
            key_of(make_problem("cloth", {.cloth_size = 5}), times, {"gsl-rk8pd"}));
  // The default reference is named in the key as what it resolves to.
  EXPECT_EQ(key_of(p, times, {""}), key_of(p, times, {"closed-form"}));
  // CVODE's N_Vector, for the first solver and for the cross-check's.
  const std::string adams = key_of(p, times, {"cvode-adams"});
  EXPECT_NE(key_of(p, times, {"cvode-adams", false, 0, 0, "sundials-serial"}), adams);
  EXPECT_EQ(key_of(p, times, {"cvode-adams", false, 0, 0, "odeval"}), adams);  // the default, named
  EXPECT_NE(key_of(p, times, {"gsl-rk8pd", true, 0, 0, "sundials-serial"}), key_of(p, times, {"gsl-rk8pd", true}));
}

TEST(ReferenceSource, ItsCvodeVectorIsThatOfEveryRequestThatNamesNone) {
  const TempDir dir;
  const Problem p = make_problem("kepler-eccentric");
  const auto times = output_times(p.t0, p.t0 + p.scales.time, p.scales.time / 5);
  std::ostringstream warnings;
  ReferenceSource serial(ReferenceCache(dir.path()), test_build(), warnings, "sundials-serial");
  const ProblemReference a = serial.get(p, times, {"cvode-adams"});
  EXPECT_NE(a.settings.find("serial N_Vector"), std::string::npos) << a.settings;
  // The same request through a source with the default vector: another key.
  ReferenceSource odeval(ReferenceCache(dir.path()), test_build(), warnings);
  const ProblemReference b = odeval.get(p, times, {"cvode-adams"});
  EXPECT_EQ(odeval.solves(), 1);
  EXPECT_NE(b.settings.find("odeval N_Vector"), std::string::npos) << b.settings;
  // Named in the request, the source's vector does not apply.
  const ProblemReference c = serial.get(p, times, {"cvode-adams", false, 0, 0, "odeval"});
  EXPECT_NE(c.settings.find("odeval N_Vector"), std::string::npos) << c.settings;
  EXPECT_EQ(serial.solves(), 1);  // c is b's solution, from the cache
  for (std::size_t k = 0; k < a.states.size(); ++k) EXPECT_TRUE(a.states[k].data() == b.states[k].data()) << k;
}

TEST(ReferenceKey, NoneForAClosedFormHeldOnlyAsCode) {
  Problem p = make_problem("spring");
  p.closed_form.reset();  // p.exact remains: the scene cannot say what it computes
  EXPECT_FALSE(reference_key_text(p, spring_times(p), {"closed-form"}, test_build()));
}

TEST(ReferenceCache, RoundTripIsBitForBit) {
  const TempDir dir;
  const Problem p = make_problem("kepler-eccentric");
  const auto times = output_times(p.t0, p.t0 + 2 * p.scales.time, p.scales.time / 7);
  const ReferenceRequest request{"gsl-rk8pd", true};
  const ProblemReference solved = solve_problem_reference(p, times, request);
  ASSERT_TRUE(solved.ok()) << solved.failure;
  ASSERT_TRUE(solved.error.measured()) << solved.error.method;
  const ReferenceCache cache(dir.path());
  std::ostringstream warnings;
  const std::string key = key_of(p, times, request);
  ASSERT_TRUE(cache.store(key, solved, warnings));
  const auto loaded = cache.load(key, warnings);
  ASSERT_TRUE(loaded);
  expect_identical(solved, *loaded);
  EXPECT_EQ(warnings.str(), "");
  EXPECT_TRUE(fs::exists(cache.entry_path(key)));
  EXPECT_EQ(cache.entry_path(key).parent_path(), dir.path() / "references");
}

TEST(ReferenceCache, AFailedReferenceIsStoredWithItsFailure) {
  const TempDir dir;
  const Problem p = make_problem("kepler-eccentric");
  const auto times = output_times(p.t0, p.t0 + p.scales.time, p.scales.time / 3);
  const ReferenceRequest request{"cvode-adams", false, 2};  // two steps per output: too few
  const ProblemReference failed = solve_problem_reference(p, times, request);
  ASSERT_FALSE(failed.ok());
  const ReferenceCache cache(dir.path());
  std::ostringstream warnings;
  ASSERT_TRUE(cache.store(key_of(p, times, request), failed, warnings));
  const auto loaded = cache.load(key_of(p, times, request), warnings);
  ASSERT_TRUE(loaded);
  EXPECT_FALSE(loaded->ok());
  expect_identical(failed, *loaded);
}

TEST(ReferenceCache, AnotherKeyIsAQuietMiss) {
  const TempDir dir;
  const Problem p = make_problem("spring");
  const auto times = spring_times(p);
  const ReferenceCache cache(dir.path());
  std::ostringstream warnings;
  ASSERT_TRUE(cache.store(key_of(p, times, {"gsl-rk8pd"}), solve_problem_reference(p, times, {"gsl-rk8pd"}), warnings));
  EXPECT_FALSE(cache.load(key_of(p, times, {"cvode-adams"}), warnings));
  BuildIdentity next = test_build();
  next.revision = "v1.0-1-g0123456789ab";
  EXPECT_FALSE(cache.load(key_of(p, times, {"gsl-rk8pd"}, next), warnings));
  EXPECT_EQ(warnings.str(), "");
}

// Damages the stored entry of `key` with `damage(bytes)`.
template <class Damage>
void damage_entry(const ReferenceCache& cache, const std::string& key, Damage damage) {
  const fs::path file = cache.entry_path(key);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  damage(bytes);
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(ReferenceCache, CorruptTruncatedOrForeignEntriesAreMissesWithAWarning) {
  const TempDir dir;
  const Problem p = make_problem("spring");
  const auto times = spring_times(p);
  const ReferenceCache cache(dir.path());
  const std::string key = key_of(p, times, {"gsl-rk8pd"});
  const ProblemReference solved = solve_problem_reference(p, times, {"gsl-rk8pd"});
  const auto expect_warned_miss = [&](const std::string& what) {
    std::ostringstream warnings;
    EXPECT_FALSE(cache.load(key, warnings)) << what;
    EXPECT_NE(warnings.str().find(cache.entry_path(key).string()), std::string::npos) << warnings.str();
    EXPECT_NE(warnings.str().find(what), std::string::npos) << warnings.str();
  };
  std::ostringstream ignored;
  ASSERT_TRUE(cache.store(key, solved, ignored));
  damage_entry(cache, key, [](std::string& b) { b[b.size() / 2] ^= 0x01; });  // one bit in a state
  expect_warned_miss("checksum mismatch");
  ASSERT_TRUE(cache.store(key, solved, ignored));
  damage_entry(cache, key, [](std::string& b) { b.resize(b.size() - 100); });
  expect_warned_miss("truncated");
  damage_entry(cache, key, [](std::string& b) { b = "garbage"; });
  expect_warned_miss("not an odeval cache entry");
  // Another key's complete entry under this key's name: what a hash collision would look like.
  const std::string other = key_of(p, times, {"cvode-adams"});
  ASSERT_TRUE(cache.store(other, solve_problem_reference(p, times, {"cvode-adams"}), ignored));
  fs::copy_file(cache.entry_path(other), cache.entry_path(key), fs::copy_options::overwrite_existing);
  expect_warned_miss("another key");
}

// An entry cut short whose length field was cut to match (the layout: a
// magic line, the payload's length as 8 little-endian bytes, the payload,
// its 32-byte SHA-256): only the checksum can tell.
TEST(ReferenceCache, ATruncatedEntryWithAMatchingLengthFailsItsChecksum) {
  const TempDir dir;
  const Problem p = make_problem("spring");
  const auto times = spring_times(p);
  const ReferenceCache cache(dir.path());
  const std::string key = key_of(p, times, {"gsl-rk8pd"});
  std::ostringstream warnings;
  ASSERT_TRUE(cache.store(key, solve_problem_reference(p, times, {"gsl-rk8pd"}), warnings));
  damage_entry(cache, key, [](std::string& b) {
    const std::size_t header = b.find('\n') + 1;
    std::uint64_t size = 0;
    for (int i = 0; i < 8; ++i) size |= std::uint64_t{static_cast<unsigned char>(b[header + i])} << (8 * i);
    ASSERT_EQ(header + 8 + size + 32, b.size());
    size -= 100;
    for (int i = 0; i < 8; ++i) b[header + i] = static_cast<char>(size >> (8 * i));
    b.erase(header + 8 + size, 100);  // the payload's last 100 bytes
  });
  EXPECT_FALSE(cache.load(key, warnings));
  EXPECT_NE(warnings.str().find("checksum mismatch"), std::string::npos) << warnings.str();
  EXPECT_NE(warnings.str().find(cache.entry_path(key).string()), std::string::npos) << warnings.str();
}

TEST(ReferenceSource, ASecondRunSolvesNothingAndGetsTheSameReference) {
  const TempDir dir;
  const Problem p = make_problem("kepler-eccentric");
  const auto times = output_times(p.t0, p.t0 + p.scales.time, p.scales.time / 5);
  const ReferenceRequest request{"", true};
  std::ostringstream warnings;
  ReferenceSource first(ReferenceCache(dir.path()), test_build(), warnings);
  const ProblemReference a = first.get(p, times, request);
  const ProblemReference again = first.get(p, times, request);  // within the run: shared, not re-solved
  EXPECT_EQ(first.solves(), 1);
  EXPECT_EQ(first.cache_hits(), 0);
  ReferenceSource second(ReferenceCache(dir.path()), test_build(), warnings);
  const ProblemReference b = second.get(p, times, request);
  EXPECT_EQ(second.solves(), 0);
  EXPECT_EQ(second.cache_hits(), 1);
  expect_identical(a, b);
  expect_identical(a, again);
  EXPECT_EQ(warnings.str(), "");
}

TEST(ReferenceSource, ACorruptEntryIsRecomputedAndReplaced) {
  const TempDir dir;
  const Problem p = make_problem("spring");
  const auto times = spring_times(p);
  const ReferenceRequest request{"gsl-rk8pd"};
  std::ostringstream warnings;
  const ProblemReference original =
      ReferenceSource(ReferenceCache(dir.path()), test_build(), warnings).get(p, times, request);
  const ReferenceCache cache(dir.path());
  damage_entry(cache, key_of(p, times, request), [](std::string& b) { b.resize(b.size() / 2); });
  ReferenceSource rerun(ReferenceCache(dir.path()), test_build(), warnings);
  const ProblemReference recomputed = rerun.get(p, times, request);
  EXPECT_EQ(rerun.solves(), 1);
  EXPECT_EQ(rerun.cache_hits(), 0);
  EXPECT_NE(warnings.str().find("recomputing"), std::string::npos) << warnings.str();
  EXPECT_EQ(recomputed.states, original.states);
  ReferenceSource third(ReferenceCache(dir.path()), test_build(), warnings);
  (void)third.get(p, times, request);
  EXPECT_EQ(third.cache_hits(), 1);  // the recomputed entry replaced the corrupt one
}

// A flipped byte in an entry: the source warns, solves the reference again
// (the same states), and the new entry replaces the corrupt one.
TEST(ReferenceSource, AFlippedByteIsDetectedAndTheReferenceSolvedAgain) {
  const TempDir dir;
  const Problem p = make_problem("kepler-eccentric");
  const auto times = output_times(p.t0, p.t0 + p.scales.time, p.scales.time / 5);
  const ReferenceRequest request{"gsl-rk8pd"};
  std::ostringstream warnings;
  const ProblemReference original =
      ReferenceSource(ReferenceCache(dir.path()), test_build(), warnings).get(p, times, request);
  const ReferenceCache cache(dir.path());
  damage_entry(cache, key_of(p, times, request), [](std::string& b) { b[b.size() * 2 / 3] ^= 0x10; });
  ReferenceSource rerun(ReferenceCache(dir.path()), test_build(), warnings);
  const ProblemReference recomputed = rerun.get(p, times, request);
  EXPECT_EQ(rerun.solves(), 1);
  EXPECT_EQ(rerun.cache_hits(), 0);
  EXPECT_NE(warnings.str().find("checksum mismatch"), std::string::npos) << warnings.str();
  EXPECT_NE(warnings.str().find("recomputing"), std::string::npos) << warnings.str();
  EXPECT_EQ(recomputed.states, original.states);  // solved again: the same states, another solve time
  EXPECT_EQ(recomputed.times, original.times);
  ReferenceSource third(ReferenceCache(dir.path()), test_build(), warnings);
  expect_identical(recomputed, third.get(p, times, request));
  EXPECT_EQ(third.cache_hits(), 1);
}

TEST(ReferenceSource, AnUntrustedBuildUsesNoCache) {
  const TempDir dir;
  const Problem p = make_problem("spring");
  BuildIdentity unknown = test_build();
  unknown.revision = "unknown";
  std::ostringstream warnings;
  ReferenceSource source(ReferenceCache(dir.path()), unknown, warnings);
  EXPECT_NE(warnings.str().find("reference cache off"), std::string::npos);
  (void)source.get(p, spring_times(p), {"gsl-rk8pd"});
  EXPECT_EQ(source.solves(), 1);
  EXPECT_FALSE(fs::exists(dir.path() / "references"));
}

TEST(ReferenceCacheDir, FollowsTheXdgRule) {
  EXPECT_EQ(default_reference_cache_dir("/x/cache", "/home/u"), fs::path("/x/cache/odeval"));
  EXPECT_EQ(default_reference_cache_dir("relative", "/home/u"), fs::path("/home/u/.cache/odeval"));
  EXPECT_EQ(default_reference_cache_dir("", "/home/u"), fs::path("/home/u/.cache/odeval"));
  EXPECT_EQ(default_reference_cache_dir(nullptr, "/home/u"), fs::path("/home/u/.cache/odeval"));
  EXPECT_FALSE(default_reference_cache_dir(nullptr, nullptr));
  EXPECT_FALSE(default_reference_cache_dir(nullptr, "relative"));
}

}  // namespace
}  // namespace odeval

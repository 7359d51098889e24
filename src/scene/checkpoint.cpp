// Checkpoint (de)serialisation: the version-5 byte format of checkpoint.h.
//
// The checksum is boost's CRC-32 (boost/crc.hpp: header-only, and Boost is already a
// dependency through CGAL, so nothing new is linked; zlib's crc32 computes the same IEEE
// 802.3 polynomial but would add a link dependency to this stage). CRC-32 finds every burst
// error up to 32 bits and any other corruption with probability 1 - 2^-32: enough against
// flipped bytes and torn copies; it is no defence against deliberate tampering.
#include "memshell/scene/checkpoint.h"

#include <boost/crc.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <system_error>
#include <type_traits>

#include "memshell/core/error.h"
#include "memshell/output/atomic_file.h"

namespace memshell::scene {

namespace {

constexpr char kMagic[8] = {'M', 'S', 'H', 'C', 'K', 'P', 'T', '\0'};
constexpr std::uint32_t kVersion = 5;
// magic, u32 version, u64 body size; the u32 CRC-32 follows the body.
constexpr std::size_t kHeaderSize = sizeof kMagic + sizeof(std::uint32_t) + sizeof(std::uint64_t);
constexpr std::size_t kCrcSize = sizeof(std::uint32_t);

std::uint32_t crc32(const char* data, std::size_t n) {
  boost::crc_32_type crc;
  crc.process_bytes(data, n);
  return crc.checksum();
}

[[noreturn]] void corrupt(const std::string& what, const std::string& file) {
  throw InputError("corrupt checkpoint: " + what, file, "--resume");
}

class Writer {
 public:
  template <class T>
  void pod(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&v);
    out_.append(p, sizeof v);
  }
  void u64(std::size_t n) { pod(static_cast<std::uint64_t>(n)); }
  void str(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  void doubles(const double* d, std::size_t n) {
    out_.append(reinterpret_cast<const char*>(d), n * sizeof(double));
  }
  void matrix(const Eigen::MatrixX3d& m) {
    u64(static_cast<std::size_t>(m.rows()));
    u64(static_cast<std::size_t>(m.cols()));
    doubles(m.data(), static_cast<std::size_t>(m.size()));
  }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(const std::string& b, std::string file) : b_(b), file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& what) const {
    corrupt(what + " at byte " + std::to_string(pos_) + " of " + std::to_string(b_.size()), file_);
  }
  void need(std::size_t n, const char* what) {
    if (n > b_.size() - pos_) fail(what);
  }
  template <class T>
  T pod(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof v);
    pos_ += sizeof v;
    return v;
  }
  std::size_t u64(const char* what) {
    const auto v = pod<std::uint64_t>(what);
    if (v > b_.size()) fail(what);  // no count can exceed the file size
    return static_cast<std::size_t>(v);
  }
  std::string str(const char* what) {
    const std::size_t n = u64(what);
    need(n, what);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void doubles(double* d, std::size_t n, const char* what) {
    if (n > (b_.size() - pos_) / sizeof(double)) fail(what);
    if (n == 0) return;  // (an empty field's data() may be null: memcpy wants a valid pointer)
    std::memcpy(d, b_.data() + pos_, n * sizeof(double));
    pos_ += n * sizeof(double);
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isfinite(d[k])) fail(std::string("non-finite value in ") + what);
  }
  Eigen::MatrixX3d matrix(const char* what) {
    const std::size_t rows = u64(what), cols = u64(what);
    if (cols != 3) fail(what);
    Eigen::MatrixX3d m(static_cast<Eigen::Index>(rows), 3);
    doubles(m.data(), rows * 3, what);
    return m;
  }
  bool at_end() const { return pos_ == b_.size(); }

 private:
  const std::string& b_;
  std::string file_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string checkpoint_bytes(const Checkpoint& c) {
  Writer w;
  w.bytes().append(kMagic, sizeof kMagic);
  w.pod(kVersion);
  w.u64(0);  // the body size, filled in below
  w.str(c.case_text);
  w.u64(c.next_step);
  w.matrix(c.state.x);
  w.matrix(c.state.X);
  w.u64(static_cast<std::size_t>(c.state.multipliers.size()));
  w.doubles(c.state.multipliers.data(), static_cast<std::size_t>(c.state.multipliers.size()));
  w.u64(c.records.size());
  for (const auto& r : c.records) {
    w.pod(static_cast<std::int32_t>(r.step));
    for (double v : {r.parameter, r.energy.bending, r.energy.gaussian, r.energy.tension,
                     r.energy.constraint, r.energy.total, r.area})
      w.pod(v);
    w.pod(static_cast<std::uint8_t>(r.volume.has_value()));
    if (r.volume) w.pod(*r.volume);
    w.pod(r.residual);
    w.pod(static_cast<std::int32_t>(r.newton_iterations));
    w.pod(static_cast<std::uint8_t>(r.negative_eigenvalues.has_value()));
    if (r.negative_eigenvalues) w.pod(static_cast<std::int32_t>(*r.negative_eigenvalues));
    w.pod(static_cast<std::uint8_t>(r.min_eigenvalue.has_value()));
    if (r.min_eigenvalue) w.pod(*r.min_eigenvalue);
    w.u64(r.smallest_eigenvalues.size());
    w.doubles(r.smallest_eigenvalues.data(), r.smallest_eigenvalues.size());
    w.u64(r.measures.size());
    for (const auto& [name, value] : r.measures) {
      w.str(name);
      w.pod(value);
    }
  }
  w.u64(c.critical_points.size());
  for (const auto& p : c.critical_points) {
    w.pod(static_cast<std::int32_t>(p.step));
    w.pod(p.parameter);
    w.str(p.type);
    w.pod(p.eigenvalue);
    w.pod(static_cast<std::int32_t>(p.index));
    w.pod(p.cosine);
    w.pod(static_cast<std::uint8_t>(p.located));
  }
  w.u64(c.local_area_multipliers.size());
  w.doubles(c.local_area_multipliers.data(), c.local_area_multipliers.size());
  w.u64(c.rim_multipliers.size());
  w.doubles(c.rim_multipliers.data(), c.rim_multipliers.size());
  std::string& b = w.bytes();
  const std::uint64_t body = b.size() - kHeaderSize;
  std::memcpy(b.data() + sizeof kMagic + sizeof(std::uint32_t), &body, sizeof body);
  w.pod(crc32(b.data(), b.size()));
  return std::move(b);
}

namespace {

/// The body size the header announces, after checking magic and version.
/// @param[in] header  the first kHeaderSize bytes (fewer: truncated)
std::uint64_t announced_body_size(const std::string& header, const std::string& file) {
  if (header.size() < kHeaderSize)
    corrupt("truncated header (" + std::to_string(header.size()) + " bytes)", file);
  if (std::memcmp(header.data(), kMagic, sizeof kMagic) != 0)
    corrupt("not a memshell checkpoint (bad magic)", file);
  std::uint32_t version = 0;
  std::memcpy(&version, header.data() + sizeof kMagic, sizeof version);
  if (version != kVersion)
    corrupt("format version " + std::to_string(version) + " is not supported (this build " +
                "reads version " + std::to_string(kVersion) +
                "; rerun the case to write a new one)",
            file);
  std::uint64_t body = 0;
  std::memcpy(&body, header.data() + sizeof kMagic + sizeof version, sizeof body);
  return body;
}

}  // namespace

Checkpoint parse_checkpoint(const std::string& bytes, const std::string& file) {
  const std::uint64_t body = announced_body_size(bytes.substr(0, kHeaderSize), file);
  if (body > bytes.size() || kHeaderSize + body + kCrcSize != bytes.size())
    corrupt("size " + std::to_string(bytes.size()) + " bytes, the header announces " +
                (body > bytes.size() ? std::string("more")
                                     : std::to_string(kHeaderSize + body + kCrcSize)),
            file);
  std::uint32_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - kCrcSize, kCrcSize);
  if (stored != crc32(bytes.data(), bytes.size() - kCrcSize)) corrupt("checksum mismatch", file);
  const std::string content = bytes.substr(0, bytes.size() - kCrcSize);
  Reader r(content, file);
  for (std::size_t i = 0; i < kHeaderSize; ++i) r.pod<char>("header");
  Checkpoint c;
  c.case_text = r.str("case text");
  c.next_step = r.u64("step index");
  c.state.x = r.matrix("state x");
  c.state.X = r.matrix("state X");
  if (c.state.X.rows() != c.state.x.rows()) r.fail("state X rows");
  const std::size_t n_mult = r.u64("multipliers");
  c.state.multipliers.resize(static_cast<Eigen::Index>(n_mult));
  r.doubles(c.state.multipliers.data(), n_mult, "multipliers");
  const std::size_t n_records = r.u64("step records");
  if (n_records != c.next_step) r.fail("step record count");
  for (std::size_t k = 0; k < n_records; ++k) {
    output::StepRecord s;
    s.step = r.pod<std::int32_t>("step record");
    for (double* v : {&s.parameter, &s.energy.bending, &s.energy.gaussian, &s.energy.tension,
                      &s.energy.constraint, &s.energy.total, &s.area})
      *v = r.pod<double>("step record");
    if (r.pod<std::uint8_t>("step record") != 0) s.volume = r.pod<double>("step record");
    s.residual = r.pod<double>("step record");
    s.newton_iterations = r.pod<std::int32_t>("step record");
    if (r.pod<std::uint8_t>("step record") != 0)
      s.negative_eigenvalues = r.pod<std::int32_t>("step record");
    if (r.pod<std::uint8_t>("step record") != 0) s.min_eigenvalue = r.pod<double>("step record");
    s.smallest_eigenvalues.resize(r.u64("eigenvalues"));
    r.doubles(s.smallest_eigenvalues.data(), s.smallest_eigenvalues.size(), "eigenvalues");
    const std::size_t n_meas = r.u64("measures");
    for (std::size_t m = 0; m < n_meas; ++m) {
      std::string name = r.str("measure name");
      const double value = r.pod<double>("measure value");
      s.measures.emplace_back(std::move(name), value);
    }
    c.records.push_back(std::move(s));
  }
  const std::size_t n_critical = r.u64("critical points");
  for (std::size_t k = 0; k < n_critical; ++k) {
    output::CriticalPointRecord p;
    p.step = r.pod<std::int32_t>("critical point");
    p.parameter = r.pod<double>("critical point");
    p.type = r.str("critical point type");
    p.eigenvalue = r.pod<double>("critical point");
    p.index = r.pod<std::int32_t>("critical point");
    p.cosine = r.pod<double>("critical point");
    p.located = r.pod<std::uint8_t>("critical point") != 0;
    c.critical_points.push_back(std::move(p));
  }
  c.local_area_multipliers.resize(r.u64("local area multipliers"));
  r.doubles(c.local_area_multipliers.data(), c.local_area_multipliers.size(),
            "local area multipliers");
  c.rim_multipliers.resize(r.u64("rim multipliers"));
  r.doubles(c.rim_multipliers.data(), c.rim_multipliers.size(), "rim multipliers");
  if (!r.at_end()) r.fail("trailing bytes");
  return c;
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  output::write_file_atomically(file, checkpoint_bytes(c));
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);  // (follows symlinks)
  if (!fs::exists(st))
    throw InputError(
        "no checkpoint to resume from (the run wrote none or the directory is "
        "not a run directory)",
        file.string(), "--resume");
  // Only a regular file has a size to check against the header before reading: a directory,
  // a device (a link to /dev/zero) or a pipe is refused without reading from it.
  if (!fs::is_regular_file(st)) corrupt("not a regular file", file.string());
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) corrupt("cannot read its size: " + ec.message(), file.string());
  std::ifstream in(file, std::ios::binary);
  if (!in) corrupt("cannot be opened", file.string());
  std::string header(kHeaderSize, '\0');
  in.read(header.data(), static_cast<std::streamsize>(kHeaderSize));
  header.resize(static_cast<std::size_t>(in.gcount()));
  const std::uint64_t body = announced_body_size(header, file.string());
  if (body > size || kHeaderSize + body + kCrcSize != size)
    corrupt("size " + std::to_string(size) + " bytes, the header announces " +
                (body > size ? std::string("more") : std::to_string(kHeaderSize + body + kCrcSize)),
            file.string());
  std::string bytes = std::move(header);
  bytes.resize(static_cast<std::size_t>(size));
  in.read(bytes.data() + kHeaderSize, static_cast<std::streamsize>(size - kHeaderSize));
  if (static_cast<std::uintmax_t>(in.gcount()) != size - kHeaderSize)
    corrupt("shorter than its size while being read", file.string());
  return parse_checkpoint(bytes, file.string());
}

}  // namespace memshell::scene

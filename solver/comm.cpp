#include "solver/comm.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#ifdef RHEO_WITH_MPI
#include <mpi.h>
#endif

namespace rheo {

// ---- exact sums ----------------------------------------------------------------------------
namespace {
constexpr std::int64_t kBase = std::int64_t{1} << 32;
constexpr std::int64_t kLow = kBase - 1;
}  // namespace

void ExactSum::add(double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  const bool negative = (bits >> 63) != 0;
  if (biased == 0x7ff) {
    if ((bits & ((std::uint64_t{1} << 52) - 1)) != 0) ++nan_;
    else if (negative) ++neg_inf_;
    else ++pos_inf_;
    return;
  }
  std::uint64_t m = bits & ((std::uint64_t{1} << 52) - 1);
  int k = 0;  // x = m 2^(k - 1074)
  if (biased != 0) {
    m |= std::uint64_t{1} << 52;
    k = biased - 1;
  }
  if (m == 0) return;
  const int b = k / 32, s = k % 32;
  // m 2^s = (m_hi 2^32 + m_lo) 2^s, over digits b, b + 1, b + 2 (d1 below 2^33).
  const std::uint64_t t = (m & 0xffffffffu) << s, u = (m >> 32) << s;
  const auto d0 = static_cast<std::int64_t>(t & 0xffffffffu),
             d1 = static_cast<std::int64_t>((t >> 32) + (u & 0xffffffffu)), d2 = static_cast<std::int64_t>(u >> 32);
  const auto ub = static_cast<std::size_t>(b);
  if (negative) {
    d_[ub] -= d0; d_[ub + 1] -= d1; d_[ub + 2] -= d2;
  } else {
    d_[ub] += d0; d_[ub + 1] += d1; d_[ub + 2] += d2;
  }
  if (++since_carry_ == (std::int64_t{1} << 29)) carry();
}

void ExactSum::carry() {
  for (std::size_t i = 0; i + 1 < d_.size(); ++i) {
    const std::int64_t low = d_[i] & kLow;  // d mod 2^32, in [0, 2^32), also for negative d
    d_[i + 1] += (d_[i] - low) / kBase;
    d_[i] = low;
  }
  since_carry_ = 0;
}

void ExactSum::merge(const ExactSum& o) {
  ExactSum a = o;
  a.carry();
  carry();
  for (std::size_t i = 0; i < d_.size(); ++i) d_[i] += a.d_[i];
  nan_ += o.nan_;
  pos_inf_ += o.pos_inf_;
  neg_inf_ += o.neg_inf_;
  carry();
}

std::array<std::int64_t, ExactSum::kDigits + 3> ExactSum::canonical() const {
  ExactSum a = *this;
  a.carry();
  std::array<std::int64_t, kDigits + 3> out{};
  std::copy(a.d_.begin(), a.d_.end(), out.begin());
  out[kDigits] = nan_;
  out[kDigits + 1] = pos_inf_;
  out[kDigits + 2] = neg_inf_;
  return out;
}

ExactSum ExactSum::from(const std::array<std::int64_t, kDigits + 3>& s) {
  ExactSum a;
  std::copy(s.begin(), s.begin() + kDigits, a.d_.begin());
  a.nan_ = s[kDigits];
  a.pos_inf_ = s[kDigits + 1];
  a.neg_inf_ = s[kDigits + 2];
  a.carry();
  return a;
}

double ExactSum::value() const {
  if (nan_ > 0 || (pos_inf_ > 0 && neg_inf_ > 0)) return std::numeric_limits<double>::quiet_NaN();
  if (pos_inf_ > 0) return std::numeric_limits<double>::infinity();
  if (neg_inf_ > 0) return -std::numeric_limits<double>::infinity();
  ExactSum a = *this;
  a.carry();
  const bool negative = a.d_.back() < 0;
  if (negative) {
    for (auto& d : a.d_) d = -d;
    a.carry();
  }
  int top = kDigits - 1;
  while (top >= 0 && a.d_[static_cast<std::size_t>(top)] == 0) --top;
  if (top < 0) return 0.0;
  // The top three digits (96 bits, more than a double's 53) in extended precision, scaled once.
  const int low = std::max(0, top - 2);
  long double r = 0.0L;
  for (int i = top; i >= low; --i) r = r * 4294967296.0L + static_cast<long double>(a.d_[static_cast<std::size_t>(i)]);
  const double v = static_cast<double>(std::ldexp(r, 32 * low - 1074));
  return negative ? -v : v;
}

// ---- the processes ------------------------------------------------------------------------
namespace {
class Clock {
 public:
  Clock(double& total, std::uint64_t& calls) : total_(total), start_(std::chrono::steady_clock::now()) { ++calls; }
  ~Clock() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  Clock(const Clock&) = delete;
  Clock& operator=(const Clock&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};
}  // namespace

Comm& Comm::world() {
  static Comm c;
  return c;
}

#ifdef RHEO_WITH_MPI
bool Comm::mpi_build() { return true; }

void Comm::init(int& argc, char**& argv) {
  int provided = 0;
  // Threads (OpenMP) never call MPI: only the main thread communicates.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  Comm& c = world();
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
}

void Comm::finalize() {
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
}

void Comm::abort(int code) {
  int started = 0;
  MPI_Initialized(&started);
  if (started && world().size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

double Comm::max(double x) const {
  if (size_ == 1) return x;
  Clock c(seconds_, collectives_);
  double r = x;
  MPI_Allreduce(&x, &r, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return r;
}

double Comm::min(double x) const {
  if (size_ == 1) return x;
  Clock c(seconds_, collectives_);
  double r = x;
  MPI_Allreduce(&x, &r, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return r;
}

std::int64_t Comm::sum(std::int64_t x) const {
  if (size_ == 1) return x;
  Clock c(seconds_, collectives_);
  std::int64_t r = x;
  MPI_Allreduce(&x, &r, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  return r;
}

std::int64_t Comm::min(std::int64_t x) const {
  if (size_ == 1) return x;
  Clock c(seconds_, collectives_);
  std::int64_t r = x;
  MPI_Allreduce(&x, &r, 1, MPI_INT64_T, MPI_MIN, MPI_COMM_WORLD);
  return r;
}

void Comm::min(std::vector<double>& v) const {
  if (size_ == 1 || v.empty()) return;
  Clock c(seconds_, collectives_);
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
}

void Comm::sum(std::vector<std::int64_t>& v) const {
  if (size_ == 1 || v.empty()) return;
  Clock c(seconds_, collectives_);
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
}

double Comm::sum(const ExactSum& s) const {
  if (size_ == 1) return s.value();
  auto digits = s.canonical();  // each digit below 2^32: a sum over 2^31 ranks fits
  {
    Clock c(seconds_, collectives_);
    MPI_Allreduce(MPI_IN_PLACE, digits.data(), static_cast<int>(digits.size()), MPI_INT64_T, MPI_SUM,
                  MPI_COMM_WORLD);
  }
  return ExactSum::from(digits).value();
}

std::string Comm::broadcast(const std::string& text, int from) const {
  if (size_ == 1) return text;
  Clock c(seconds_, collectives_);
  auto n = static_cast<std::int64_t>(text.size());
  MPI_Bcast(&n, 1, MPI_INT64_T, from, MPI_COMM_WORLD);
  std::string out = rank_ == from ? text : std::string(static_cast<std::size_t>(n), '\0');
  MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, from, MPI_COMM_WORLD);
  return out;
}

void Comm::exchange(const std::vector<char>& send, int to, std::vector<char>& recv, int from) const {
  if (to == rank_ && from == rank_) {
    recv = send;
    return;
  }
  Clock c(seconds_, messages_);
  const int dest = to < 0 ? MPI_PROC_NULL : to, source = from < 0 ? MPI_PROC_NULL : from;
  std::uint64_t n_send = send.size(), n_recv = 0;
  MPI_Sendrecv(&n_send, 1, MPI_UINT64_T, dest, 1, &n_recv, 1, MPI_UINT64_T, source, 1, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
  if (source == MPI_PROC_NULL) n_recv = 0;
  recv.resize(n_recv);
  // Messages beyond 2^31 bytes (a halo of tens of millions of particles) go in pieces.
  constexpr std::uint64_t kPiece = std::uint64_t{1} << 30;
  std::uint64_t sent = 0, got = 0;
  while (sent < n_send || got < n_recv) {
    const auto s = static_cast<int>(std::min(kPiece, n_send - sent));
    const auto r = static_cast<int>(std::min(kPiece, n_recv - got));
    MPI_Sendrecv(send.data() + sent, s, MPI_CHAR, sent < n_send ? dest : MPI_PROC_NULL, 2, recv.data() + got, r,
                 MPI_CHAR, got < n_recv ? source : MPI_PROC_NULL, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    sent += static_cast<std::uint64_t>(s);
    got += static_cast<std::uint64_t>(r);
  }
  if (dest != MPI_PROC_NULL) bytes_sent_ += n_send;
}

void Comm::all_to_all(const std::vector<std::vector<char>>& send, std::vector<char>& recv) const {
  if (size_ == 1) {
    recv = send.empty() ? std::vector<char>{} : send[0];
    return;
  }
  Clock c(seconds_, collectives_);
  const auto P = static_cast<std::size_t>(size_);
  std::vector<int> n_send(P), n_recv(P), off_send(P), off_recv(P);
  std::vector<char> flat;
  for (std::size_t r = 0; r < P; ++r) {
    n_send[r] = static_cast<int>(send[r].size());
    off_send[r] = static_cast<int>(flat.size());
    flat.insert(flat.end(), send[r].begin(), send[r].end());
    if (static_cast<int>(r) != rank_) bytes_sent_ += send[r].size();
  }
  MPI_Alltoall(n_send.data(), 1, MPI_INT, n_recv.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int total = 0;
  for (std::size_t r = 0; r < P; ++r) {
    off_recv[r] = total;
    total += n_recv[r];
  }
  recv.resize(static_cast<std::size_t>(total));
  MPI_Alltoallv(flat.data(), n_send.data(), off_send.data(), MPI_CHAR, recv.data(), n_recv.data(), off_recv.data(),
                MPI_CHAR, MPI_COMM_WORLD);
}

std::vector<char> Comm::gather(const std::vector<char>& bytes) const {
  if (size_ == 1) return bytes;
  Clock c(seconds_, collectives_);
  const auto P = static_cast<std::size_t>(size_);
  const auto n = static_cast<std::int64_t>(bytes.size());
  std::vector<std::int64_t> counts(P);
  MPI_Gather(&n, 1, MPI_INT64_T, counts.data(), 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
  if (rank_ != 0) {
    bytes_sent_ += bytes.size();
    MPI_Send(bytes.data(), static_cast<int>(n), MPI_CHAR, 0, 3, MPI_COMM_WORLD);
    return {};
  }
  std::vector<char> out(bytes);
  for (std::size_t r = 1; r < P; ++r) {
    const std::size_t at = out.size();
    out.resize(at + static_cast<std::size_t>(counts[r]));
    MPI_Recv(out.data() + at, static_cast<int>(counts[r]), MPI_CHAR, static_cast<int>(r), 3, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
  }
  return out;
}

std::vector<char> Comm::all_gather(const std::vector<char>& bytes) const {
  if (size_ == 1) return bytes;
  Clock c(seconds_, collectives_);
  const auto P = static_cast<std::size_t>(size_);
  int n = static_cast<int>(bytes.size());
  std::vector<int> counts(P), offsets(P);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int total = 0;
  for (std::size_t r = 0; r < P; ++r) {
    offsets[r] = total;
    total += counts[r];
  }
  std::vector<char> out(static_cast<std::size_t>(total));
  MPI_Allgatherv(bytes.data(), n, MPI_CHAR, out.data(), counts.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD);
  bytes_sent_ += bytes.size() * (P - 1);
  return out;
}

void Comm::barrier() const {
  if (size_ == 1) return;
  Clock c(seconds_, collectives_);
  MPI_Barrier(MPI_COMM_WORLD);
}

#else  // one process: every collective is the identity

bool Comm::mpi_build() { return false; }
void Comm::init(int&, char**&) {}
void Comm::finalize() {}
void Comm::abort(int code) { std::exit(code); }
double Comm::max(double x) const { return x; }
double Comm::min(double x) const { return x; }
std::int64_t Comm::sum(std::int64_t x) const { return x; }
std::int64_t Comm::min(std::int64_t x) const { return x; }
void Comm::min(std::vector<double>&) const {}
void Comm::sum(std::vector<std::int64_t>&) const {}
double Comm::sum(const ExactSum& s) const { return s.value(); }
std::string Comm::broadcast(const std::string& text, int) const { return text; }
void Comm::exchange(const std::vector<char>& send, int to, std::vector<char>& recv, int from) const {
  if (to == 0 && from == 0) recv = send;
  else recv.clear();
}
void Comm::all_to_all(const std::vector<std::vector<char>>& send, std::vector<char>& recv) const {
  recv = send.empty() ? std::vector<char>{} : send[0];
}
std::vector<char> Comm::gather(const std::vector<char>& bytes) const { return bytes; }
std::vector<char> Comm::all_gather(const std::vector<char>& bytes) const { return bytes; }
void Comm::barrier() const {}

#endif

}  // namespace rheo

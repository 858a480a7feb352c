#pragma once
// The processes of a run and what they exchange. A serial build (and an MPI build run on one
// rank) has one process, and every operation here is the identity; a build with
// -DRHEO_WITH_MPI=ON runs one process per rank, and these are the only calls that talk to other
// ranks (solver/comm.cpp). Every operation is collective: each rank calls it, in the same order.
//
// Results must not depend on the number of ranks, so sums of doubles across particles go
// through ExactSum: the exact sum of its terms, rounded once, whatever the order in which terms
// are added or partial sums merged (threads, ranks).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rheo {

// The exact sum of doubles. A finite double is m 2^e with |m| < 2^53 and e >= -1074; its
// value is added, split into 32-bit digits, to the digits of a fixed-point number that spans
// every double (2^-1074 to 2^1024). Digits are int64, so 2^31 terms can be added before the
// digits must be carried (add() carries every 2^29 terms). The sum is the same number for any
// order of additions and merges; value() rounds that number to a double (within one unit in the
// last place, and a function of the number alone).
class ExactSum {
 public:
  static constexpr int kDigits = 68;  // 2098 bits of range plus the carries
  void add(double x);
  ExactSum& operator+=(double x) { add(x); return *this; }
  void merge(const ExactSum& o);
  double value() const;
  // Digits in canonical form (every digit in [0, 2^32) but the last, which holds the sign),
  // followed by the counts of NaN, +inf and -inf terms: what ranks add up (Comm::sum).
  std::array<std::int64_t, kDigits + 3> canonical() const;
  static ExactSum from(const std::array<std::int64_t, kDigits + 3>& sum_of_canonical);

 private:
  void carry();
  std::array<std::int64_t, kDigits> d_{};
  std::int64_t nan_ = 0, pos_inf_ = 0, neg_inf_ = 0;
  std::int64_t since_carry_ = 0;
};

// What a rank's communication came to (Comm::tally), added up over a span of the run.
struct CommTally {
  double seconds = 0.0;
  std::uint64_t bytes = 0, exchanges = 0, collectives = 0;
  CommTally& operator+=(const CommTally& o) {
    seconds += o.seconds;
    bytes += o.bytes;
    exchanges += o.exchanges;
    collectives += o.collectives;
    return *this;
  }
  CommTally operator-(const CommTally& o) const {
    return {seconds - o.seconds, bytes - o.bytes, exchanges - o.exchanges, collectives - o.collectives};
  }
};

class Comm {
 public:
  // The processes of this run (the world communicator). Single-process until init().
  static Comm& world();
  // Starts MPI (a no-op in a serial build); finalize() ends it. main() calls both.
  static void init(int& argc, char**& argv);
  static void finalize();
  // Ends every rank at once with this exit code (an error that only this rank has seen, which
  // the others would wait for forever). In a serial build: std::exit(code).
  [[noreturn]] static void abort(int code);
  // Whether this build can run on several ranks.
  static bool mpi_build();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  double max(double x) const;
  double min(double x) const;
  std::int64_t sum(std::int64_t x) const;
  std::int64_t min(std::int64_t x) const;
  // Every rank gets the exact sum over ranks, rounded once.
  double sum(const ExactSum& s) const;
  // Element by element, for vectors of the same length on every rank.
  void min(std::vector<double>& v) const;
  void sum(std::vector<std::int64_t>& v) const;
  bool any(bool b) const { return sum(std::int64_t{b ? 1 : 0}) > 0; }
  // The text of `from` on every rank.
  std::string broadcast(const std::string& text, int from) const;
  // Sends `send` to rank `to` and receives `recv` from rank `from` (either may be this rank,
  // or -1 for none: nothing sent, or recv left empty).
  void exchange(const std::vector<char>& send, int to, std::vector<char>& recv, int from) const;
  // send[r] goes to rank r; recv gets what every rank sent this one, in rank order.
  void all_to_all(const std::vector<std::vector<char>>& send, std::vector<char>& recv) const;
  // The root gets every rank's bytes, in rank order; other ranks get nothing.
  std::vector<char> gather(const std::vector<char>& bytes) const;
  // Every rank gets every rank's bytes, in rank order.
  std::vector<char> all_gather(const std::vector<char>& bytes) const;
  void barrier() const;

  // Seconds spent in the calls above (the communication share in the stage table), bytes this
  // rank sent, exchanges with another rank (each a message of sizes and one of values) and
  // collective calls (reductions, broadcasts, gathers: about log2(ranks) message latencies each).
  double seconds() const { return seconds_; }
  std::uint64_t bytes_sent() const { return bytes_sent_; }
  std::uint64_t exchanges() const { return messages_; }
  std::uint64_t collectives() const { return collectives_; }
  CommTally tally() const { return {seconds_, bytes_sent_, messages_, collectives_}; }

 private:
  int rank_ = 0, size_ = 1;
  mutable double seconds_ = 0.0;
  mutable std::uint64_t bytes_sent_ = 0, messages_ = 0, collectives_ = 0;
};

}  // namespace rheo

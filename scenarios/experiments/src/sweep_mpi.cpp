// The MPI backend of the sweep: rank 0 coordinates and writes the database, ranks 1…N−1 run
// trials. Protocol (point-to-point on MPI_COMM_WORLD, every payload a byte string):
//   start    rank 0 → all (MPI_Bcast): 1 byte ok flag + the 16-digit sweep id
//   request  worker → 0 (kTagRequest): the worker's first message, asking for work
//   result   worker → 0 (kTagResult): an optional rejection, then one chunk's trial records
//   assign   0 → worker (kTagAssign): the global indices (cell · trials + trial) of a chunk
//   stop     0 → worker (kTagStop): no more work; the worker returns
// Rank 0 keeps two chunks assigned to each worker (the next one waits while it runs one), sends
// them before it writes the records it got, and sends the stop once a worker has none left.
#include "telos/scenarios/sweep_mpi.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "stored_trials.hpp"
#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"
#include "telos/scenarios/sweep_grid.hpp"
#include "telos/scenarios/thread_pool.hpp"

#if TELOS_HAVE_MPI
#define OMPI_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace telos::scenarios {

#if !TELOS_HAVE_MPI

bool mpi_built() { return false; }

MpiSession::MpiSession() {
  throw std::runtime_error("telos was built without MPI (no MPI::MPI_CXX at configure time)");
}
MpiSession::~MpiSession() = default;
bool MpiSession::meet(std::chrono::milliseconds) const { return false; }

std::optional<SweepReport> run_sweep_mpi(const MpiSession&, const TrialRunner&, const SweepSpec&,
                                         const std::filesystem::path&, const SweepOptions&) {
  throw std::runtime_error("telos was built without MPI");
}

#else

namespace {

constexpr int kTagResult = 1;
constexpr int kTagAssign = 2;
constexpr int kTagStop = 3;
constexpr int kTagRequest = 4;
// Chunks assigned to a worker ahead of its results, so that the next one is waiting when it
// finishes one.
constexpr int kAhead = 2;
constexpr std::size_t kIdLength = 16;

// Little helpers to write and read a byte string (native byte order: all ranks run the same
// binary on one kind of machine).
class Writer {
 public:
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(const std::string& s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  std::vector<char>& bytes() { return bytes_; }

 private:
  void raw(const void* p, std::size_t n) {
    const auto* c = static_cast<const char*>(p);
    bytes_.insert(bytes_.end(), c, c + n);
  }
  std::vector<char> bytes_;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& bytes) : bytes_(bytes) {}
  std::uint64_t u64() {
    std::uint64_t v = 0;
    raw(&v, sizeof v);
    return v;
  }
  double f64() {
    double v = 0;
    raw(&v, sizeof v);
    return v;
  }
  std::string str() {
    const std::size_t n = u64();
    TELOS_CHECK(n <= bytes_.size() - at_, "an MPI message ends inside a string");
    std::string s(bytes_.data() + at_, n);
    at_ += n;
    return s;
  }
  [[nodiscard]] bool done() const { return at_ == bytes_.size(); }

 private:
  void raw(void* p, std::size_t n) {
    TELOS_CHECK(n <= bytes_.size() - at_, "an MPI message ends early");
    std::memcpy(p, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

constexpr std::uint64_t kNone = ~std::uint64_t{0};

// A worker's answer: what it ran, and the first cell the runner rejected, if any.
struct WorkerResult {
  std::vector<TrialRecord> records;
  std::optional<InputError> rejected;
};

std::vector<char> encode(const WorkerResult& result) {
  Writer w;
  w.u64(result.rejected ? 1 : 0);
  if (result.rejected) {
    const auto& where = result.rejected->where();
    w.str(where.file);
    w.u64(where.line ? static_cast<std::uint64_t>(*where.line) : kNone);
    w.u64(where.column ? static_cast<std::uint64_t>(*where.column) : kNone);
    w.str(result.rejected->message());
  }
  w.u64(result.records.size());
  for (const auto& r : result.records) {
    w.u64(r.cell);
    w.u64(r.trial);
    w.u64(r.seed);
    w.str(to_string(r.status));
    w.u64(r.metrics.size());
    for (const auto& [name, value] : r.metrics) {
      w.str(name);
      w.f64(value);
    }
  }
  return std::move(w.bytes());
}

WorkerResult decode(const std::vector<char>& bytes) {
  Reader r(bytes);
  WorkerResult result;
  if (r.u64() != 0) {
    InputLocation where(r.str());
    const auto line = r.u64();
    const auto column = r.u64();
    if (line != kNone) where.line = static_cast<int>(line);
    if (column != kNone) where.column = static_cast<int>(column);
    result.rejected.emplace(where, r.str());
  }
  result.records.resize(r.u64());
  for (auto& rec : result.records) {
    rec.cell = r.u64();
    rec.trial = r.u64();
    rec.seed = r.u64();
    rec.status = parse_trial_status(r.str(), "an MPI result message");
    rec.metrics.resize(r.u64());
    for (auto& [name, value] : rec.metrics) {
      name = r.str();
      value = r.f64();
    }
  }
  TELOS_CHECK(r.done(), "an MPI result message has trailing bytes");
  return result;
}

void send_bytes(const std::vector<char>& bytes, int dest, int tag) {
  TELOS_CHECK(bytes.size() <= static_cast<std::size_t>(std::numeric_limits<int>::max()),
              "an MPI message is under 2 GiB");
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD);
}

std::vector<char> receive_bytes(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::vector<char> bytes(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

// Runs one trial as `run_sweep` does: a thrown InputError rejects the cell, any other exception
// is stored as status "error: <what>".
void run_trial(const TrialRunner& runner, const SweepSpec& spec,
               const std::vector<std::vector<Override> >& cells, std::size_t cell,
               std::size_t trial, std::mutex& mutex, WorkerResult& result) {
  TrialRecord record{cell, trial, trial_seed(spec.seed, cell, trial), {}, {}};
  if (auto rejected = run_trial_into(runner, cells, record)) {
    std::lock_guard lock(mutex);
    if (!result.rejected) result.rejected = std::move(rejected);
    return;
  }
  std::lock_guard lock(mutex);
  result.records.push_back(std::move(record));
}

void work(const TrialRunner& runner, const SweepSpec& spec, const SweepOptions& options) {
  const std::size_t cell_count = spec.grid.cell_count();
  std::vector<std::vector<Override> > cells(cell_count);
  for (std::size_t c = 0; c < cell_count; ++c) cells[c] = spec.grid.cell(c);
  const std::size_t threads = options.threads == 0 ? 1 : options.threads;
  std::optional<ThreadPool> pool;
  if (threads > 1) pool.emplace(threads);

  WorkerResult result;  // the first message: no records, a request for work
  std::mutex mutex;
  int tag = kTagRequest;
  while (true) {
    send_bytes(encode(result), 0, tag);
    tag = kTagResult;
    result = WorkerResult{};
    // As on rank 0: poll and sleep rather than spin in a blocking probe, so that waiting
    // workers leave the cores to rank 0 and the running ones.
    MPI_Status status;
    int flag = 0;
    while (true) {
      MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (flag) break;
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    const auto bytes = receive_bytes(status);
    if (status.MPI_TAG == kTagStop) return;
    TELOS_CHECK(status.MPI_TAG == kTagAssign, "a worker receives assignments or a stop");
    TELOS_CHECK(bytes.size() % sizeof(std::uint64_t) == 0, "an assignment is whole indices");
    std::vector<std::uint64_t> indices(bytes.size() / sizeof(std::uint64_t));
    std::memcpy(indices.data(), bytes.data(), bytes.size());
    for (const auto i : indices) {
      const std::size_t cell = i / spec.trials;
      const std::size_t trial = i % spec.trials;
      TELOS_CHECK(cell < cell_count, "an assigned trial lies inside the sweep");
      if (pool) {
        pool->submit(
            [&, cell, trial] { run_trial(runner, spec, cells, cell, trial, mutex, result); });
      } else {
        run_trial(runner, spec, cells, cell, trial, mutex, result);
      }
    }
    if (pool) pool->wait_idle();
  }
}

SweepReport coordinate(const MpiSession& session, const SweepSpec& spec,
                       const std::filesystem::path& db_path, const SweepOptions& options) {
  // Open and check the database before any worker starts; a refusal stops every rank.
  std::optional<ResultsDatabase> db;
  std::exception_ptr failure;
  SweepReport report;
  report.id = spec.id();
  std::vector<std::uint64_t> todo;
  const std::size_t cell_count = spec.grid.cell_count();
  const std::size_t trials = spec.trials;
  std::vector<std::size_t> missing(cell_count, 0);
  try {
    db.emplace(ResultsDatabase::open(db_path));
    db->begin_sweep(spec, options.version);
    check_stored_trials(*db, cell_count, trials);
    const std::size_t all = cell_count * trials;
    std::vector<char> skip(all, 0);
    for (std::size_t i = 0; i < all; ++i) {
      if (options.shard.contains(i / trials, i % trials, trials)) {
        ++missing[i / trials];
        ++report.total;
      } else {
        skip[i] = 1;
      }
    }
    for (const auto& [cell, trial] : db->completed_trials()) {
      TELOS_CHECK(cell < cell_count && trial < trials, "a stored trial lies outside its sweep");
      if (skip[cell * trials + trial]) continue;
      skip[cell * trials + trial] = 1;
      --missing[cell];
      ++report.already_done;
    }
    for (std::size_t i = 0; i < all; ++i) {
      if (!skip[i]) todo.push_back(i);
    }
  } catch (...) {
    failure = std::current_exception();
  }
  std::vector<char> start(1 + kIdLength, 0);
  start[0] = failure ? 0 : 1;
  std::memcpy(start.data() + 1, report.id.data(), std::min(kIdLength, report.id.size()));
  MPI_Bcast(start.data(), static_cast<int>(start.size()), MPI_BYTE, 0, MPI_COMM_WORLD);
  if (failure) std::rethrow_exception(failure);

  std::optional<InputError> rejected;
  try {
    std::vector<std::vector<Override> > cells(cell_count);
    for (std::size_t c = 0; c < cell_count; ++c) cells[c] = spec.grid.cell(c);
    SweepProgress progress(options.progress_stream, options.progress_style, report.total,
                           report.already_done);
    const std::size_t threads = options.threads == 0 ? 1 : options.threads;
    const std::size_t chunk = options.mpi_chunk != 0 ? options.mpi_chunk : 4 * threads;
    std::size_t next = 0;
    int active = session.size() - 1;
    std::vector<int> outstanding(static_cast<std::size_t>(session.size()), 0);
    const auto idle_wait = std::chrono::microseconds(50);
    while (active > 0) {
      // Polling with a short sleep instead of a blocking receive: MPI's blocking calls spin, and
      // rank 0 would take a whole core from the workers.
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (!flag) {
        std::this_thread::sleep_for(idle_wait);
        continue;
      }
      auto result = decode(receive_bytes(status));
      if (result.rejected && !rejected) rejected = std::move(result.rejected);
      int& ahead = outstanding[static_cast<std::size_t>(status.MPI_SOURCE)];
      if (status.MPI_TAG == kTagResult) --ahead;
      while (ahead < kAhead && !rejected && !failure && next < todo.size()) {
        const std::size_t n = std::min(chunk, todo.size() - next);
        std::vector<char> bytes(n * sizeof(std::uint64_t));
        std::memcpy(bytes.data(), todo.data() + next, bytes.size());
        next += n;
        send_bytes(bytes, status.MPI_SOURCE, kTagAssign);
        ++ahead;
      }
      if (ahead == 0) {
        MPI_Send(nullptr, 0, MPI_BYTE, status.MPI_SOURCE, kTagStop, MPI_COMM_WORLD);
        --active;
      }
      if (result.records.empty() || failure) continue;
      auto& batch = result.records;
      sort_trials(batch);
      try {
        db->write_trials(batch);
      } catch (...) {
        failure = std::current_exception();  // stop handing out work, let the workers finish
        continue;
      }
      count_stored_trials(batch, report, progress, missing, cells);
    }
    progress.finish();
  } catch (const std::exception& e) {
    // The workers would wait for rank 0 for ever: take the job down (the committed trials stay).
    std::fprintf(stderr, "telos: MPI rank 0: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  if (failure) std::rethrow_exception(failure);
  if (rejected) throw *rejected;
  return report;
}

}  // namespace

bool mpi_built() { return true; }

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

bool MpiSession::meet(std::chrono::milliseconds timeout) const {
  MPI_Request request = MPI_REQUEST_NULL;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done != 0) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

std::optional<SweepReport> run_sweep_mpi(const MpiSession& session, const TrialRunner& runner,
                                         const SweepSpec& spec,
                                         const std::filesystem::path& db_path,
                                         const SweepOptions& options) {
  TELOS_CHECK(session.size() >= 2, "an MPI sweep needs a coordinator and a worker");
  TELOS_CHECK(spec.trials >= 1, "a sweep needs at least one trial per cell");
  TELOS_CHECK(spec.scenario_hash == runner.scenario_hash(),
              "the sweep spec must name the runner's scenario hash");
  if (session.rank() == 0) return coordinate(session, spec, db_path, options);

  std::vector<char> start(1 + kIdLength, 0);
  MPI_Bcast(start.data(), static_cast<int>(start.size()), MPI_BYTE, 0, MPI_COMM_WORLD);
  if (start[0] == 0) return std::nullopt;  // rank 0 refused the database and says why
  const std::string id = spec.id();
  if (std::string(start.data() + 1, kIdLength) != id) {
    std::fprintf(stderr,
                 "telos: MPI rank %d computes sweep %s but rank 0 runs sweep %.16s; start every "
                 "rank with the same command\n",
                 session.rank(), id.c_str(), start.data() + 1);
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  try {
    work(runner, spec, options);
  } catch (const std::exception& e) {
    // Rank 0 would wait for this worker for ever: take the job down (the committed trials stay).
    std::fprintf(stderr, "telos: MPI rank %d: %s\n", session.rank(), e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  return std::nullopt;
}

#endif

}  // namespace telos::scenarios

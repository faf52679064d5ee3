#include "blastsph/parallel/comm.hpp"

#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>

#ifdef BLASTSPH_HAVE_MPI
#include <mpi.h>
#endif

namespace blastsph::comm {

namespace {
bool g_started = false;  // MPI was initialised by init()
int g_rank = 0, g_size = 1;

#ifdef BLASTSPH_HAVE_MPI
bool under_launcher() {
  if (const char* no = std::getenv("BLASTSPH_NO_MPI"); no && *no && std::strcmp(no, "0") != 0) return false;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}
int to_int(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("comm: a message of more than 2 GiB");
  return static_cast<int>(n);
}
std::vector<int> displacements(const std::vector<int>& counts) {
  std::vector<int> d(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) d[r] = d[r - 1] + counts[r - 1];
  return d;
}
#endif
}  // namespace

void init(int* argc, char*** argv) {
#ifdef BLASTSPH_HAVE_MPI
  if (!under_launcher()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
#else
  (void)argc;
  (void)argv;
#endif
}

void finalize() {
#ifdef BLASTSPH_HAVE_MPI
  if (g_started) MPI_Finalize();
  g_started = false;
#endif
}

bool built_with_mpi() {
#ifdef BLASTSPH_HAVE_MPI
  return true;
#else
  return false;
#endif
}

int rank() { return g_rank; }
int size() { return g_size; }

#ifdef BLASTSPH_HAVE_MPI
namespace {
template <class T>
T reduce_one(T v, MPI_Datatype t, MPI_Op op) {
  if (g_size > 1) MPI_Allreduce(MPI_IN_PLACE, &v, 1, t, op, MPI_COMM_WORLD);
  return v;
}
void reduce_many(double* v, std::size_t n, MPI_Op op) {
  if (g_size > 1 && n > 0) MPI_Allreduce(MPI_IN_PLACE, v, to_int(n), MPI_DOUBLE, op, MPI_COMM_WORLD);
}
}  // namespace
double min(double v) { return reduce_one(v, MPI_DOUBLE, MPI_MIN); }
double max(double v) { return reduce_one(v, MPI_DOUBLE, MPI_MAX); }
double sum(double v) { return reduce_one(v, MPI_DOUBLE, MPI_SUM); }
std::int64_t sum(std::int64_t v) { return reduce_one(v, MPI_INT64_T, MPI_SUM); }
std::int64_t max(std::int64_t v) { return reduce_one(v, MPI_INT64_T, MPI_MAX); }
void sum(double* v, std::size_t n) { reduce_many(v, n, MPI_SUM); }
void min(double* v, std::size_t n) { reduce_many(v, n, MPI_MIN); }
void max(double* v, std::size_t n) { reduce_many(v, n, MPI_MAX); }

std::vector<char> allgather(const void* send, std::size_t bytes) {
  std::vector<char> out(bytes * static_cast<std::size_t>(g_size));
  if (g_size == 1) {
    if (bytes) std::memcpy(out.data(), send, bytes);
    return out;
  }
  MPI_Allgather(send, to_int(bytes), MPI_BYTE, out.data(), to_int(bytes), MPI_BYTE, MPI_COMM_WORLD);
  return out;
}

std::vector<char> allgatherv(const std::vector<char>& send, std::vector<std::size_t>* counts) {
  if (g_size == 1) {
    if (counts) *counts = {send.size()};
    return send;
  }
  int mine = to_int(send.size());
  std::vector<int> c(static_cast<std::size_t>(g_size));
  MPI_Allgather(&mine, 1, MPI_INT, c.data(), 1, MPI_INT, MPI_COMM_WORLD);
  const std::vector<int> d = displacements(c);
  std::vector<char> out(static_cast<std::size_t>(d.back()) + static_cast<std::size_t>(c.back()));
  MPI_Allgatherv(send.data(), mine, MPI_BYTE, out.data(), c.data(), d.data(), MPI_BYTE, MPI_COMM_WORLD);
  if (counts) counts->assign(c.begin(), c.end());
  return out;
}

std::vector<char> gatherv(const std::vector<char>& send, int root_rank, std::vector<std::size_t>* counts) {
  if (g_size == 1) {
    if (counts) *counts = {send.size()};
    return send;
  }
  int mine = to_int(send.size());
  std::vector<int> c(static_cast<std::size_t>(g_size));
  MPI_Gather(&mine, 1, MPI_INT, c.data(), 1, MPI_INT, root_rank, MPI_COMM_WORLD);
  std::vector<char> out;
  std::vector<int> d;
  if (g_rank == root_rank) {
    d = displacements(c);
    out.resize(static_cast<std::size_t>(d.back()) + static_cast<std::size_t>(c.back()));
    if (counts) counts->assign(c.begin(), c.end());
  }
  MPI_Gatherv(send.data(), mine, MPI_BYTE, out.data(), c.data(), d.data(), MPI_BYTE, root_rank, MPI_COMM_WORLD);
  return out;
}

std::vector<std::vector<char>> alltoallv(const std::vector<std::vector<char>>& send) {
  const auto P = static_cast<std::size_t>(g_size);
  if (send.size() != P) throw std::invalid_argument("comm::alltoallv: one buffer per rank");
  if (g_size == 1) return send;
  std::vector<int> sc(P), rc(P);
  for (std::size_t r = 0; r < P; ++r) sc[r] = to_int(send[r].size());
  MPI_Alltoall(sc.data(), 1, MPI_INT, rc.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<char> sbuf, rbuf;
  const std::vector<int> sd = displacements(sc), rd = displacements(rc);
  sbuf.reserve(static_cast<std::size_t>(sd.back() + sc.back()));
  for (const auto& b : send) sbuf.insert(sbuf.end(), b.begin(), b.end());
  rbuf.resize(static_cast<std::size_t>(rd.back() + rc.back()));
  MPI_Alltoallv(sbuf.data(), sc.data(), sd.data(), MPI_BYTE, rbuf.data(), rc.data(), rd.data(), MPI_BYTE,
                MPI_COMM_WORLD);
  std::vector<std::vector<char>> out(P);
  for (std::size_t r = 0; r < P; ++r)
    out[r].assign(rbuf.begin() + rd[r], rbuf.begin() + rd[r] + rc[r]);
  return out;
}

std::string broadcast(const std::string& s, int root_rank) {
  if (g_size == 1) return s;
  long long n = static_cast<long long>(s.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, root_rank, MPI_COMM_WORLD);
  std::string out = g_rank == root_rank ? s : std::string(static_cast<std::size_t>(n), '\0');
  MPI_Bcast(out.data(), to_int(static_cast<std::size_t>(n)), MPI_CHAR, root_rank, MPI_COMM_WORLD);
  return out;
}

void barrier() {
  if (g_size > 1) MPI_Barrier(MPI_COMM_WORLD);
}

void abort(int code) {
  if (g_started) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

#else  // one rank: every collective is the identity

double min(double v) { return v; }
double max(double v) { return v; }
double sum(double v) { return v; }
std::int64_t sum(std::int64_t v) { return v; }
std::int64_t max(std::int64_t v) { return v; }
void sum(double*, std::size_t) {}
void min(double*, std::size_t) {}
void max(double*, std::size_t) {}
std::vector<char> allgather(const void* send, std::size_t bytes) {
  std::vector<char> out(bytes);
  if (bytes) std::memcpy(out.data(), send, bytes);
  return out;
}
std::vector<char> allgatherv(const std::vector<char>& send, std::vector<std::size_t>* counts) {
  if (counts) *counts = {send.size()};
  return send;
}
std::vector<char> gatherv(const std::vector<char>& send, int, std::vector<std::size_t>* counts) {
  if (counts) *counts = {send.size()};
  return send;
}
std::vector<std::vector<char>> alltoallv(const std::vector<std::vector<char>>& send) { return send; }
std::string broadcast(const std::string& s, int) { return s; }
void barrier() {}
void abort(int code) { std::exit(code); }
#endif

}  // namespace blastsph::comm

#pragma once
/// \file comm.hpp
/// The message passing that the domain decomposition and the driver need
/// (docs/parallel.md), over MPI_COMM_WORLD. Only comm.cpp sees <mpi.h>; a
/// build without MPI, or a run not started by an MPI launcher (mpirun sets
/// OMPI_COMM_WORLD_SIZE / PMIX_RANK), is one rank and every call below is
/// the identity, so serial runs never initialise MPI. BLASTSPH_NO_MPI=1 in
/// the environment makes a process one rank even under a launcher (the
/// design runs that `blastsph study` starts on each of its ranks).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace blastsph::comm {

/// MPI_Init_thread (funneled: only the main thread communicates) when the
/// process was started by an MPI launcher; otherwise nothing.
void init(int* argc, char*** argv);
/// MPI_Finalize if init started MPI.
void finalize();
/// Whether this build can run on several ranks.
bool built_with_mpi();

int rank();
int size();
inline bool parallel() { return size() > 1; }
inline bool root() { return rank() == 0; }

double min(double v);
double max(double v);
double sum(double v);
std::int64_t sum(std::int64_t v);
std::int64_t max(std::int64_t v);
/// In-place element-wise sum of v[0, n) over the ranks.
void sum(double* v, std::size_t n);
/// In-place element-wise min / max of v[0, n) over the ranks.
void min(double* v, std::size_t n);
void max(double* v, std::size_t n);

/// Every rank's `bytes` bytes at send, concatenated in rank order.
std::vector<char> allgather(const void* send, std::size_t bytes);
/// Every rank's buffer, concatenated in rank order (sizes may differ);
/// `counts` (may be null) receives each rank's byte count.
std::vector<char> allgatherv(const std::vector<char>& send, std::vector<std::size_t>* counts = nullptr);
/// The buffers of all ranks concatenated in rank order on `root_rank`
/// (empty elsewhere); `counts` as for allgatherv, on the root.
std::vector<char> gatherv(const std::vector<char>& send, int root_rank, std::vector<std::size_t>* counts = nullptr);
/// send[r] goes to rank r; returns recv[s], what rank s sent here.
std::vector<std::vector<char>> alltoallv(const std::vector<std::vector<char>>& send);
/// `s` as held by root_rank, on every rank.
std::string broadcast(const std::string& s, int root_rank);
void barrier();
/// End every rank with `code` (MPI_Abort; std::exit on one rank).
[[noreturn]] void abort(int code);

}  // namespace blastsph::comm

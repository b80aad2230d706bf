// The build with MPI. Only the calls this project needs: init, rank and size, the ranks sharing
// a node, a gather of byte blobs to rank 0, abort. MPI counts are int, so blobs travel as a
// 64-bit size and then pieces of at most kPiece bytes; the wait for a size sleeps between polls.

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include "offline/distribute/launcher_environment.h"
#include "offline/distribute/process_group.h"

namespace lfm {
namespace {

constexpr size_t kPiece = size_t(1) << 30;
constexpr int kTagSize = 1, kTagPiece = 2;

Status mpiFailure(const char* call, int code) {
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  return Status(StatusCode::Internal, std::string(call) + " failed: " + std::string(text, size_t(length)));
}

// Completes a request without spinning: Open MPI's blocking calls poll a core flat out, and a
// rank waiting for another's share would take the core that rank is fitting on. Only for the
// size messages, which wait for the other side to finish its fitting: a large payload moves in
// fragments, one per progress call, so it is sent and received with blocking calls.
Status waitIdle(MPI_Request* request, const char* call) {
  for (;;) {
    int done = 0;
    if (int code = MPI_Test(request, &done, MPI_STATUS_IGNORE); code != MPI_SUCCESS) return mpiFailure(call, code);
    if (done) return Status::ok();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

Status sendIdle(const void* data, int count, MPI_Datatype type, int tag) {
  MPI_Request request;
  if (int code = MPI_Isend(data, count, type, 0, tag, MPI_COMM_WORLD, &request); code != MPI_SUCCESS)
    return mpiFailure("MPI_Isend", code);
  return waitIdle(&request, "MPI_Isend");
}

Status receiveIdle(void* data, int count, MPI_Datatype type, int from, int tag) {
  MPI_Request request;
  if (int code = MPI_Irecv(data, count, type, from, tag, MPI_COMM_WORLD, &request); code != MPI_SUCCESS)
    return mpiFailure("MPI_Irecv", code);
  return waitIdle(&request, "MPI_Irecv");
}

void finalizeAtExit() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

}  // namespace

bool processGroupHasMpi() { return true; }

Result<ProcessGroup*> ProcessGroup::world() {
  static ProcessGroup group;
  static Status started = [] {
    if (!launchedByMpi()) return Status::ok();
    if (int code = MPI_Init(nullptr, nullptr); code != MPI_SUCCESS) return mpiFailure("MPI_Init", code);
    std::atexit(finalizeAtExit);
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);  // a Status, not an abort
    MPI_Comm_rank(MPI_COMM_WORLD, &group.rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &group.size_);
    MPI_Comm node;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &group.local_size_);
    MPI_Comm_free(&node);
    return Status::ok();
  }();
  if (!started.isOk()) return started;
  return &group;
}

Result<std::vector<std::vector<uint8_t>>> ProcessGroup::gatherToRoot(const std::vector<uint8_t>& mine) {
  std::vector<std::vector<uint8_t>> all;
  if (size_ == 1) {
    all.push_back(mine);
    return all;
  }
  if (rank_ != 0) {
    const uint64_t size = mine.size();
    LFM_RETURN_IF_ERROR(sendIdle(&size, 1, MPI_UINT64_T, kTagSize));  // waits, asleep, until rank 0 is ready
    for (size_t at = 0; at < mine.size(); at += kPiece) {  // then blocking: a transfer needs MPI's progress calls
      const int count = int(std::min(kPiece, mine.size() - at));
      if (int code = MPI_Send(mine.data() + at, count, MPI_BYTE, 0, kTagPiece, MPI_COMM_WORLD); code != MPI_SUCCESS)
        return mpiFailure("MPI_Send", code);
    }
    return all;
  }
  all.resize(size_t(size_));
  all[0] = mine;
  for (int from = 1; from < size_; ++from) {  // rank order: the result never depends on arrival order
    uint64_t size = 0;
    LFM_RETURN_IF_ERROR(receiveIdle(&size, 1, MPI_UINT64_T, from, kTagSize));
    std::vector<uint8_t>& bytes = all[size_t(from)];
    bytes.resize(size);
    for (size_t at = 0; at < size; at += kPiece) {
      const int count = int(std::min<uint64_t>(kPiece, size - at));
      if (int code = MPI_Recv(bytes.data() + at, count, MPI_BYTE, from, kTagPiece, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          code != MPI_SUCCESS)
        return mpiFailure("MPI_Recv", code);
    }
  }
  return all;
}

void ProcessGroup::abortJob(int exit_code) {
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, exit_code);
}

}  // namespace lfm

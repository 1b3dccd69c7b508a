#include "experiments/mpi_channel.h"

#include <mpi.h>

#include <cstdlib>
#include <list>
#include <stdexcept>
#include <string>

namespace di::experiments {

struct MpiChannel::Pending {
  struct Send {
    std::string payload;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  std::list<Send> sends;

  // Frees the buffers of the sends that have completed.
  void reap() {
    for (auto it = sends.begin(); it != sends.end();) {
      int done = 0;
      MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
      it = done ? sends.erase(it) : std::next(it);
    }
  }
};

std::unique_ptr<MpiChannel> MpiChannel::open_if_launched() {
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") && !std::getenv("PMIX_RANK"))
    return nullptr;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init_thread failed");
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return std::unique_ptr<MpiChannel>(new MpiChannel(rank, size));
}

std::string MpiChannel::library_version() {
  char text[MPI_MAX_LIBRARY_VERSION_STRING];
  int length = 0;
  MPI_Get_library_version(text, &length);
  std::string v(text, static_cast<std::size_t>(length));
  const auto comma = v.find(',');
  return comma == std::string::npos ? v : v.substr(0, comma);
}

MpiChannel::MpiChannel(int rank, int size)
    : rank_(rank), size_(size), pending_(std::make_unique<Pending>()) {}

MpiChannel::~MpiChannel() {
  for (auto& s : pending_->sends)
    MPI_Wait(&s.request, MPI_STATUS_IGNORE);
  pending_->sends.clear();
  MPI_Finalize();
}

void MpiChannel::send(int to, int tag, const std::string& payload) {
  pending_->reap();
  Pending::Send& s = pending_->sends.emplace_back();
  s.payload = payload;
  MPI_Isend(s.payload.data(), static_cast<int>(s.payload.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD,
            &s.request);
}

std::optional<Channel::Message> MpiChannel::poll() {
  pending_->reap();
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag)
    return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  Message m;
  m.from = status.MPI_SOURCE;
  m.tag = status.MPI_TAG;
  m.payload.resize(static_cast<std::size_t>(count));
  MPI_Recv(m.payload.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return m;
}

void MpiChannel::abort(int code) {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

}  // namespace di::experiments

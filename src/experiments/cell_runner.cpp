#include "experiments/cell_runner.h"

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace di::experiments {

namespace {

enum Tag : int { kRequest = 1, kAssign = 2, kRow = 3, kStop = 4, kError = 5, kBye = 6 };

using Clock = std::chrono::steady_clock;

struct Finished {
  std::size_t cell = 0;
  Json row;
  std::exception_ptr error;
};

// Cells of this process run as oneTBB tasks in an arena of `threads` slots: each task takes the
// next assignment from an inbox and puts its row in an outbox for the calling thread. Everything
// the tasks touch is in one shared State (the tasks hold nothing else), so that a stopped run can
// return while cells are still in flight: the process ends soon after, without waiting for them.
class WorkerPool {
 public:
  WorkerPool(int threads, const std::function<Json(std::size_t, const Json*)>& run)
      : state_(std::make_shared<State>()),
        parallelism_(std::make_unique<tbb::global_control>(
            tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads) + 1)),
        arena_(std::make_unique<tbb::task_arena>(threads, 0)) {
    state_->run = run;
  }

  ~WorkerPool() {
    if (in_flight_ > 0) {
      // Stopped (or failed) with cells running: they outlive this object, and so must their
      // arena and state. Kept where a global still points to them, so that LeakSanitizer, which
      // does not scan oneTBB's own memory where the tasks wait, sees none of it as leaked.
      static std::mutex mutex;
      static auto* running = new std::vector<Kept>();
      const std::lock_guard lock(mutex);
      running->push_back({std::move(state_), std::move(parallelism_), std::move(arena_)});
    }
  }

  int in_flight() const { return in_flight_; }

  void push(std::size_t cell, std::optional<Json> dependency) {
    ++in_flight_;
    {
      const std::lock_guard lock(state_->mutex);
      state_->inbox.emplace_back(cell, std::move(dependency));
    }
    arena_->enqueue([state = state_] {
      std::pair<std::size_t, std::optional<Json>> work;
      {
        const std::lock_guard lock(state->mutex);
        work = std::move(state->inbox.front());
        state->inbox.pop_front();
      }
      Finished f;
      f.cell = work.first;
      try {
        f.row = state->run(work.first, work.second ? &*work.second : nullptr);
      } catch (...) {
        f.error = std::current_exception();
      }
      const std::lock_guard lock(state->mutex);
      state->outbox.push_back(std::move(f));
      state->ready.notify_one();
    });
  }

  // A finished cell, waiting up to `wait` for one.
  std::optional<Finished> pop(std::chrono::milliseconds wait) {
    std::unique_lock lock(state_->mutex);
    if (state_->outbox.empty() && wait.count() > 0)
      state_->ready.wait_for(lock, wait, [&] { return !state_->outbox.empty(); });
    if (state_->outbox.empty())
      return std::nullopt;
    Finished f = std::move(state_->outbox.front());
    state_->outbox.pop_front();
    --in_flight_;
    return f;
  }

 private:
  struct State {
    std::mutex mutex;
    std::condition_variable ready;
    std::function<Json(std::size_t, const Json*)> run;
    std::deque<std::pair<std::size_t, std::optional<Json>>> inbox;  // one per task enqueued
    std::deque<Finished> outbox;
  };
  struct Kept {
    std::shared_ptr<State> state;
    std::unique_ptr<tbb::global_control> parallelism;
    std::unique_ptr<tbb::task_arena> arena;
  };
  std::shared_ptr<State> state_;
  std::unique_ptr<tbb::global_control> parallelism_;
  std::unique_ptr<tbb::task_arena> arena_;
  int in_flight_ = 0;
};

std::string rethrow_message(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "unknown exception";
  }
}

// Rank 0 (or the only process): the scheduler.
bool coordinate(const std::vector<int>& depends_on, const std::map<std::size_t, Json>& done,
                const std::function<Json(std::size_t, const Json*)>& run, Channel* channel,
                const CellRunnerOptions& options) {
  std::map<std::size_t, Json> rows = done;
  std::set<std::size_t> pending;
  for (std::size_t c = 0; c < depends_on.size(); ++c)
    if (!rows.count(c))
      pending.insert(c);
  const std::size_t total = depends_on.size();
  WorkerPool pool(options.threads, run);
  std::deque<int> waiting;  // ranks that asked for a cell
  int remote_in_flight = 0;

  // The lowest-numbered pending cell whose dependency is done, with that dependency's row.
  const auto next_ready = [&]() -> std::optional<std::pair<std::size_t, std::optional<Json>>> {
    for (auto it = pending.begin(); it != pending.end(); ++it) {
      const int d = depends_on[*it];
      if (d >= 0 && !rows.count(static_cast<std::size_t>(d)))
        continue;
      std::optional<Json> dependency;
      if (d >= 0)
        dependency = rows.at(static_cast<std::size_t>(d));
      const std::size_t c = *it;
      pending.erase(it);
      return std::make_pair(c, std::move(dependency));
    }
    return std::nullopt;
  };
  const auto record = [&](std::size_t c, Json row) {
    if (options.on_row)
      options.on_row(c, row);
    rows[c] = std::move(row);
  };
  const auto stop_ranks = [&] {
    if (channel)
      for (int r = 1; r < channel->size(); ++r)
        channel->send(r, kStop, "");
  };

  auto last_progress = Clock::now();
  while (true) {
    if (options.stop_requested && options.stop_requested()) {
      stop_ranks();
      return false;
    }
    while (pool.in_flight() < options.threads) {
      auto next = next_ready();
      if (!next)
        break;
      pool.push(next->first, std::move(next->second));
    }
    while (!waiting.empty()) {
      auto next = next_ready();
      if (!next)
        break;
      const Json message = {{"cell", next->first},
                            {"dependency", next->second ? *next->second : Json()}};
      channel->send(waiting.front(), kAssign, message.dump());
      waiting.pop_front();
      ++remote_in_flight;
    }
    if (pending.empty() && pool.in_flight() == 0 && remote_in_flight == 0)
      break;
    bool progressed = false;
    while (channel) {
      std::optional<Channel::Message> m = channel->poll();
      if (!m)
        break;
      progressed = true;
      if (m->tag == kRequest) {
        waiting.push_back(m->from);
      } else if (m->tag == kRow) {
        Json message = Json::parse(m->payload);
        --remote_in_flight;
        record(message["cell"].get<std::size_t>(), std::move(message["row"]));
      } else if (m->tag == kError) {
        stop_ranks();
        throw std::runtime_error("rank " + std::to_string(m->from) + ": " + m->payload);
      }
    }
    for (auto wait = std::chrono::milliseconds(progressed ? 0
                                               : channel  ? 2
                                                          : 200);
         ; wait = std::chrono::milliseconds(0)) {
      std::optional<Finished> f = pool.pop(wait);
      if (!f)
        break;
      if (f->error) {
        stop_ranks();
        std::rethrow_exception(f->error);
      }
      record(f->cell, std::move(f->row));
    }
    if (options.on_progress && Clock::now() - last_progress >= std::chrono::seconds(1)) {
      last_progress = Clock::now();
      options.on_progress(rows.size(), total);
    }
  }
  if (options.on_progress)
    options.on_progress(rows.size(), total);
  if (channel) {
    // Every other rank ends with a goodbye; requests still on their way are dropped.
    stop_ranks();
    for (int goodbyes = 0; goodbyes < channel->size() - 1;) {
      std::optional<Channel::Message> m = channel->poll();
      if (!m) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      goodbyes += m->tag == kBye;
    }
  }
  return true;
}

// Ranks other than 0: ask for cells, run them, send the rows back.
bool serve(const std::function<Json(std::size_t, const Json*)>& run, Channel& channel,
           const CellRunnerOptions& options) {
  WorkerPool pool(options.threads, run);
  int outstanding = 0;  // requests not answered yet
  bool stop = false;
  while (true) {
    while (!stop && outstanding + pool.in_flight() < options.threads) {
      channel.send(0, kRequest, "");
      ++outstanding;
    }
    bool progressed = false;
    while (std::optional<Channel::Message> m = channel.poll()) {
      progressed = true;
      if (m->tag == kAssign) {
        --outstanding;
        Json message = Json::parse(m->payload);
        std::optional<Json> dependency;
        if (!message["dependency"].is_null())
          dependency = std::move(message["dependency"]);
        pool.push(message["cell"].get<std::size_t>(), std::move(dependency));
      } else if (m->tag == kStop) {
        stop = true;
      }
    }
    while (std::optional<Finished> f = pool.pop(std::chrono::milliseconds(progressed ? 0 : 2))) {
      progressed = true;
      if (f->error) {
        channel.send(0, kError, rethrow_message(f->error));
        std::rethrow_exception(f->error);
      }
      channel.send(0, kRow, Json({{"cell", f->cell}, {"row", std::move(f->row)}}).dump());
    }
    if (stop && pool.in_flight() == 0) {
      channel.send(0, kBye, "");
      return true;
    }
  }
}

}  // namespace

bool run_cells(const std::vector<int>& depends_on, const std::map<std::size_t, Json>& done,
               const std::function<Json(std::size_t, const Json*)>& run, Channel* channel,
               const CellRunnerOptions& options) {
  if (options.threads < 1)
    throw std::invalid_argument("run_cells: threads must be at least 1");
  if (channel && channel->rank() != 0)
    return serve(run, *channel, options);
  return coordinate(depends_on, done, run, channel, options);
}

}  // namespace di::experiments

#include "search/worker_threads.hpp"

#include <system_error>

namespace bowc {

CoreAffinity::CoreAffinity(int workers) {
  CPU_ZERO(&saved_);
  if (pthread_getaffinity_np(pthread_self(), sizeof saved_, &saved_) != 0) return;
  // Worker 0 (the calling thread) keeps the core it is on: moving it costs it its caches and,
  // on a virtual machine, the wait for an idle vCPU to wake.
  const int here = sched_getcpu();
  if (here >= 0 && here < CPU_SETSIZE && CPU_ISSET(here, &saved_)) cores_.push_back(here);
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &saved_) && c != here) cores_.push_back(c);
  active_ = static_cast<int>(cores_.size()) >= workers && workers > 1;
}

CoreAffinity::~CoreAffinity() {
  if (pinned_) pthread_setaffinity_np(pthread_self(), sizeof saved_, &saved_);
}

const cpu_set_t* CoreAffinity::core_of(int worker, cpu_set_t& out) const {
  if (!active_) return nullptr;
  CPU_ZERO(&out);
  CPU_SET(cores_[static_cast<std::size_t>(worker) % cores_.size()], &out);
  return &out;
}

void CoreAffinity::pin(int worker) {
  cpu_set_t one;
  if (const cpu_set_t* c = core_of(worker, one)) pinned_ = pthread_setaffinity_np(pthread_self(), sizeof one, c) == 0 || pinned_;
}

WorkerThread::WorkerThread(std::function<void()> body, const cpu_set_t* core) : shared_(std::make_shared<Shared>()) {
  shared_->body = std::move(body);
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  if (core) pthread_attr_setaffinity_np(&attr, sizeof(cpu_set_t), core);
  auto* arg = new std::shared_ptr<Shared>(shared_);
  const int rc = pthread_create(&thread_, &attr, &WorkerThread::run, arg);
  pthread_attr_destroy(&attr);
  if (rc != 0) {
    delete arg;
    throw std::system_error(rc, std::generic_category(), "pthread_create");
  }
  joinable_ = true;
}

WorkerThread::~WorkerThread() { finish(); }

void* WorkerThread::run(void* arg) {
  const std::shared_ptr<Shared> shared = std::move(*static_cast<std::shared_ptr<Shared>*>(arg));
  delete static_cast<std::shared_ptr<Shared>*>(arg);
  {
    std::lock_guard lock(shared->mutex);
    if (shared->cancelled) return nullptr;
    shared->begun = true;
  }
  shared->body();
  return nullptr;
}

void WorkerThread::finish() {
  if (!joinable_) return;
  joinable_ = false;
  bool begun;
  {
    std::lock_guard lock(shared_->mutex);
    begun = shared_->begun;
    shared_->cancelled = !begun;
  }
  began_at_finish_ = begun;
  if (begun) {
    pthread_join(thread_, nullptr);
  } else {
    shared_->body = nullptr;  // what it captured belongs to the plan, which is ending
    pthread_detach(thread_);
  }
}

}  // namespace bowc

#pragma once
// Threads that serve viewers (the recorder's serialiser, the stream server's) run below the
// planner's workers: on a machine with no core to spare, planning goes first and the stream
// catches up. Header-only and C++17, for the stream server's C++17 target.
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace bowc::server {

constexpr int kViewerThreadNice = 10;  // CFS weight 110 against a worker's 1024

// Lowers the calling thread's priority (to setpriority, Linux takes a thread id for a process id).
inline void lower_this_thread(int nice = kViewerThreadNice) {
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), nice);
}

}  // namespace bowc::server

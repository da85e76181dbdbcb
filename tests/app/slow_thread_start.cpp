// Preloaded into `pedgait serve` by tests/app/serve_test.mjs (LD_PRELOAD): every new thread
// starts 200 ms late, so that a race between a thread's start and the main thread shows every
// time, not once in a while (the server thread that had not begun to listen when the session
// ended at once).
#include <dlfcn.h>
#include <pthread.h>
#include <unistd.h>

namespace {

struct Start {
  void* (*routine)(void*);
  void* arg;
};

void* late_start(void* p) {
  const Start start = *static_cast<Start*>(p);
  delete static_cast<Start*>(p);
  ::usleep(200000);
  return start.routine(start.arg);
}

}  // namespace

extern "C" int pthread_create(pthread_t* thread, const pthread_attr_t* attr,
                              void* (*routine)(void*), void* arg) {
  using Create = int (*)(pthread_t*, const pthread_attr_t*, void* (*)(void*), void*);
  static const auto real = reinterpret_cast<Create>(::dlsym(RTLD_NEXT, "pthread_create"));
  return real(thread, attr, late_start, new Start{routine, arg});
}

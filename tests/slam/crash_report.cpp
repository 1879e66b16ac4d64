// On a fatal signal the slam test program prints the crashing thread's stack to stderr before it
// dies, so that an intermittent failure of the threaded system tests (which CI once reported as a
// bare "SegFault") leaves a trace to work from. Test-only; installed once when the program starts.
#include <execinfo.h>
#include <unistd.h>

#include <csignal>
#include <initializer_list>

namespace {

extern "C" void print_stack_and_die(int sig) {
  void* frames[64];
  const int n = backtrace(frames, 64);
  static const char kHeader[] = "\n*** fatal signal in the slam tests; stack of the crashing thread:\n";
  (void)!write(STDERR_FILENO, kHeader, sizeof kHeader - 1);
  backtrace_symbols_fd(frames, n, STDERR_FILENO);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

const bool kInstalled = [] {
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, print_stack_and_die);
  return true;
}();

}  // namespace

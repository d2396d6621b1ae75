// ThreadSanitizer defaults built into the acquisition tests (read by the TSan runtime through
// __tsan_default_options; inert in other builds; TSAN_OPTIONS adds to them).
//
// Debian's Qt is not built with -fsanitize=thread, so TSan cannot see the futex-based QMutex
// that orders Qt's event queues: a QMetaCallEvent allocated by one thread and freed by the
// other, or Qt's own wait conditions (the QtTest watchdog), look like races.
// ignore_noninstrumented_modules makes TSan disregard the memory operations of uninstrumented
// libraries (Qt, GLib) while every access of accelnav's code stays checked; the values
// accelnav hands between threads go through a std::mutex (AcquisitionController's mailbox),
// which TSan does see. die_after_fork=0: QProcess (the accelnav-cli child of tst_recorder)
// forks a multi-threaded test process and execs at once.

extern "C" const char* __tsan_default_options();

extern "C" const char* __tsan_default_options()
{
    return "ignore_noninstrumented_modules=1:die_after_fork=0";
}

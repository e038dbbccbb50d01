/* Test harness only, never shipped: the NXC subset that RoboLanes' generated programs and their
 * simulated adapters use, on Linux with pthreads, so that the very .nxc file nbc compiles for the
 * brick can also run on the PC and have its run log checked. (It stands in for robolanes_nxt.nxh:
 * generated programs include that only #ifndef RL_HOST.) Polled globals are re-read because every
 * wait loop calls nanosleep, an opaque call; good enough for a harness, not for production. */
#ifndef NXC_HOST_H
#define NXC_HOST_H
#define RL_HOST 1
#define RL_SIM 1
#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef pthread_mutex_t mutex;  /* a zeroed global is an unlocked mutex (glibc) */
typedef unsigned char byte;
typedef const char *string;
#define task void
#define main rl_nxc_main        /* NXC's "task main()" becomes "void rl_nxc_main(void)" */
#define safecall
#define until(c) while (!(c))
#define Acquire(m) pthread_mutex_lock(&(m))
#define Release(m) pthread_mutex_unlock(&(m))
#define StartTask(t) rl_host_start(t)

static void Wait(long ms)
{
    struct timespec ts = { ms / 1000, (ms % 1000) * 1000000L };
    nanosleep(&ts, NULL);
}

static double rl_now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1000.0 + ts.tv_nsec / 1e6;
}

static void *rl_trampoline(void *f) { ((void (*)(void))f)(); return NULL; }
static void rl_host_start(void (*t)(void))
{
    pthread_t thread;
    pthread_create(&thread, NULL, rl_trampoline, (void *)t);
    pthread_detach(thread);
}

#define RL_QUIT 2147483647
static double rl_t0;
static pthread_mutex_t rl_log_mutex = PTHREAD_MUTEX_INITIALIZER;
static pthread_mutex_t rl_random_mutex = PTHREAD_MUTEX_INITIALIZER;
static uint32_t rl_random_state = 1;

static void RL_LogInit(void) { rl_t0 = rl_now_ms(); }
static void RL_LogClose(void) { fflush(stdout); }
#define RL_LOG(event, action, resource, k) do { pthread_mutex_lock(&rl_log_mutex); \
    printf("%.3f %s %s %s %ld\n", rl_now_ms() - rl_t0, event, action, resource, (long)(k)); fflush(stdout); \
    pthread_mutex_unlock(&rl_log_mutex); } while (0)
#define RL_LOG_FORMAT(kind, action, k, name, format, value) do { pthread_mutex_lock(&rl_log_mutex); \
    printf("%.3f %s %s %ld%s" format "\n", rl_now_ms() - rl_t0, kind, action, (long)(k), name, value); fflush(stdout); \
    pthread_mutex_unlock(&rl_log_mutex); } while (0)
#define RL_LOG_LONG(kind, action, k, name, value) RL_LOG_FORMAT(kind, action, k, name, "%ld", (long)(value))
#define RL_LOG_FLOAT(kind, action, k, name, value) RL_LOG_FORMAT(kind, action, k, name, "%g", (double)(value))
#define RL_LOG_BOOL(kind, action, k, name, value) RL_LOG_FORMAT(kind, action, k, name, "%s", (value) ? "true" : "false")
#define RL_LOG_STRING(kind, action, k, name, value) RL_LOG_FORMAT(kind, action, k, name, "\"%s\"", (value))

static long RL_Rand(long n)    /* the brick's generator, with 32-bit wrap-around */
{
    long r;
    pthread_mutex_lock(&rl_random_mutex);
    rl_random_state = rl_random_state * 1103515245u + 12345u;
    r = (long)((int32_t)rl_random_state >> 16 & 32767) % n;
    pthread_mutex_unlock(&rl_random_mutex);
    return r;
}
#define RL_POLL() Wait(1)
#ifndef RL_TIME_PERMILLE
#define RL_TIME_PERMILLE 1000
#endif
#define RL_SIM_WAIT(low, high) do { long rl_sim_ms = (low) + RL_Rand((high) - (low) + 1); \
    Wait(rl_sim_ms / 1000 * RL_TIME_PERMILLE + rl_sim_ms % 1000 * RL_TIME_PERMILLE / 1000); } while (0)
#endif

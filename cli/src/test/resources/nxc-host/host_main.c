/* Test harness only: gcc -O1 -pthread -I<out> -I<this folder> -DRL_PROGRAM='"Seq.nxc"' host_main.c
 * Run: ./a.out --seed 7 --iterations 3 */
#include "nxc_host.h"
#include RL_PROGRAM
#undef main
#include <string.h>

int main(int argc, char **argv)
{
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!strcmp(argv[i], "--seed")) rl_random_state = (uint32_t)atol(argv[i + 1]);
        else if (!strcmp(argv[i], "--iterations")) rl_iterations = atol(argv[i + 1]);
        else { fprintf(stderr, "unknown option %s\n", argv[i]); return 2; }
    }
    printf("# %s seed %u iterations %ld\n", RL_PROGRAM, rl_random_state, (long)rl_iterations);
    rl_nxc_main();
    Wait(5);   /* let the action tasks see RL_QUIT and end */
    return 0;
}

/* guest_user.h - the guest programs' leading --uid N / --gid N options: the
 * tests run them as an unprivileged user to check the permission messages. */
#ifndef BAREBGI_TEST_GUEST_USER_H
#define BAREBGI_TEST_GUEST_USER_H

#include <grp.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Takes the options from argv[*a] on (advancing *a past them) and becomes
 * that group and user. Returns 0, or -1 if the switch failed. */
static inline int guest_user_options(int argc, char **argv, int *a)
{
    long uid = -1, gid = -1;
    while (*a + 1 < argc && strncmp(argv[*a], "--", 2) == 0) {
        if (strcmp(argv[*a], "--uid") == 0)
            uid = strtol(argv[*a + 1], NULL, 10);
        else if (strcmp(argv[*a], "--gid") == 0)
            gid = strtol(argv[*a + 1], NULL, 10);
        *a += 2;
    }
    if (gid >= 0) {
        gid_t g = (gid_t)gid;
        if (setgroups(1, &g) != 0 || setgid(g) != 0)
            return -1;
    }
    if (uid >= 0 && setuid((uid_t)uid) != 0)
        return -1;
    return 0;
}

#endif

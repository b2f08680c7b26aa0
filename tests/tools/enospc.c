/* An LD_PRELOAD library that makes a disk look full: write() and fsync() on any file whose path
 * contains $VKT_FULL_DISK_PATH fail with ENOSPC, as they would on a full filesystem. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int isFull(int fd) {
    const char* pattern = getenv("VKT_FULL_DISK_PATH");
    if (!pattern || !*pattern) return 0;
    char link[64], path[PATH_MAX];
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    const ssize_t n = readlink(link, path, sizeof path - 1);
    if (n <= 0) return 0;
    path[n] = '\0';
    return strstr(path, pattern) != NULL;
}

ssize_t write(int fd, const void* buf, size_t count) {
    static ssize_t (*real)(int, const void*, size_t);
    if (!real) real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
    if (count > 0 && isFull(fd)) {
        errno = ENOSPC;
        return -1;
    }
    return real(fd, buf, count);
}

int fsync(int fd) {
    static int (*real)(int);
    if (!real) real = (int (*)(int))dlsym(RTLD_NEXT, "fsync");
    if (isFull(fd)) {
        errno = ENOSPC;
        return -1;
    }
    return real(fd);
}

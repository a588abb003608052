/* The allocation counter of alloc_counter.h for tests written in C: link alloc_counter.cpp. */
#ifndef UBD_TESTS_SUPPORT_ALLOC_COUNTER_C_H
#define UBD_TESTS_SUPPORT_ALLOC_COUNTER_C_H
#include <stddef.h>
#ifdef __cplusplus
extern "C" {
#endif
size_t ubd_test_allocation_count(void);
/* Those made by the calling thread. */
size_t ubd_test_thread_allocation_count(void);
/* 1 when malloc/calloc/realloc are counted too (not under a sanitizer, whose runtime owns malloc). */
int ubd_test_counts_malloc(void);
#ifdef __cplusplus
}
#endif
#endif

#pragma once
//! Out of memory on demand, for tests: a program linking the target nl_allocation_failure gets a
//! global operator new that throws std::bad_alloc at the allocations asked for, as when the heap
//! cannot grow (a program of its own: the sanitizers' new/delete checks are off where it is linked).

namespace ddg {

//! From the n-th allocation on (0: the next), `count` allocations throw (-1: every one after);
//! n = -1: none. Safe to call while other threads allocate.
void failAllocations(long n, long count = 1);

}  // namespace ddg

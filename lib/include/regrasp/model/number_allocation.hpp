// Running out of memory inside GMP (and MPFR, which allocates through GMP's functions) as a C++
// std::bad_alloc instead of GMP's message and abort(), so that a program answering many queries
// can answer the one that exhausted memory with an error and go on with the next (docs/cli.md,
// "Input limits"). GMP's own default allocators abort: the routing is installed once, by the
// program (or the Python module), not by the library behind its back.
#pragma once

namespace regrasp {

/// GMP's allocation functions become malloc/realloc/free that throw std::bad_alloc where those
/// return null — if they are GMP's defaults (malloc's too, so the blocks already allocated stay
/// valid); another library's own allocators are left in place (false). Process-wide and
/// idempotent. An exception then unwinds through GMP's C frames (built with unwind tables on every
/// Debian target): the number being computed is lost and its temporaries may leak, but the
/// numbers already held stay valid.
bool route_gmp_allocation_failures();

}  // namespace regrasp

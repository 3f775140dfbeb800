// A count of every global operator new in this test binary: link counting_new.cpp into a binary
// of its own (the replacement applies to the whole program) and compare the count around a step.
#pragma once

namespace telos::test {

/// The number of global operator new / new[] calls since the program started.
long allocation_count();

}  // namespace telos::test

// an earlier chapter: fine
#include "02_early/early.h"
// flagged: a chapter names a test header
#include "support/rt_test.h"

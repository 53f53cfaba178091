#include "02_early/early.h"  // its own chapter: fine

#include "05_late/late.h"      // flagged: a later chapter
#include "ch05/late_models.h"  // flagged: a later chapter's test header

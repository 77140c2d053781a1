// The runtime's public API in one include: load a compiled rule set, run sessions on it
// (docs/embedding.md). The compiler's is fas/compile.h (fas::compiler).
#pragma once

#include "fas/error.h"
#include "fas/fact.h"
#include "fas/proof.h"
#include "fas/rule_set.h"
#include "fas/session.h"
#include "fas/time.h"
#include "fas/version.h"

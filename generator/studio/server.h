// The studio's HTTP routes on cpp-httplib (server.cpp) and the request
// checks every route shares: Host/Origin against DNS rebinding, tab ids,
// body limits, one-line messages with 4xx codes.
#pragma once
#include <memory>
#include <string>

#include "sessions.h"
#include "studio.h"

namespace httplib {
class Server;
}

namespace glassgen::studio {

// Adds every route to `server`; `tabs` and `options` outlive it. `port` is
// the bound port (Host checks name it).
void AddRoutes(httplib::Server& server, Tabs& tabs, const StudioOptions& options, int port);

}  // namespace glassgen::studio

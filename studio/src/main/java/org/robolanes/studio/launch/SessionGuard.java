package org.robolanes.studio.launch;

import java.util.List;

import org.eclipse.jetty.http.HttpStatus;
import org.eclipse.jetty.server.Handler;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.util.Callback;
import org.eclipse.jetty.util.Fields;

/**
 * Refuses, before anything else sees the request (websocket upgrades included), every request to a
 * guarded path that does not carry the session's token.
 */
final class TokenGuard extends Handler.Wrapper {

	private final String token;
	private final List<String> guarded;

	TokenGuard(Handler handler, String token, List<String> guardedPrefixes) {
		super(handler);
		this.token = token;
		this.guarded = guardedPrefixes;
	}

	@Override
	public boolean handle(Request request, Response response, Callback callback) throws Exception {
		String path = Request.getPathInContext(request);
		if (guarded.stream().anyMatch(path::startsWith)) {
			Fields query = Request.extractQueryParameters(request);
			if (!token.equals(query.getValue("token"))) {
				Response.writeError(request, response, callback, HttpStatus.FORBIDDEN_403, "This studio session needs its token.");
				return true;
			}
		}
		return super.handle(request, response, callback);
	}
}

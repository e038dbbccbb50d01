package org.robolanes.studio.launch;

import java.util.List;
import java.util.function.Predicate;

import org.eclipse.jetty.http.HttpHeader;
import org.eclipse.jetty.http.HttpStatus;
import org.eclipse.jetty.server.Handler;
import org.eclipse.jetty.server.Request;
import org.eclipse.jetty.server.Response;
import org.eclipse.jetty.util.Callback;
import org.eclipse.jetty.util.Fields;

/**
 * Refuses, before anything else sees the request (websocket upgrades included): a request whose
 * {@code Host} is not this server's own address (a DNS-rebinding page names its own host), a request
 * that a page of another origin sends ({@code Origin}), and a request to a guarded path that does not
 * carry the session's token.
 */
final class SessionGuard extends Handler.Wrapper {

	private final String token;
	private final List<String> guarded;
	private final Predicate<String> ownOrigin;

	/** {@code ownOrigin} accepts this server's origins, e.g. {@code http://127.0.0.1:PORT}. */
	SessionGuard(Handler handler, String token, List<String> guardedPrefixes, Predicate<String> ownOrigin) {
		super(handler);
		this.token = token;
		this.guarded = guardedPrefixes;
		this.ownOrigin = ownOrigin;
	}

	@Override
	public boolean handle(Request request, Response response, Callback callback) throws Exception {
		String host = request.getHeaders().get(HttpHeader.HOST);
		if (host == null || !ownOrigin.test("http://" + host)) {
			return refuse(request, response, callback, "This studio answers only at its own address.");
		}
		String origin = request.getHeaders().get(HttpHeader.ORIGIN);
		if (origin != null && !ownOrigin.test(origin)) {
			return refuse(request, response, callback, "This studio answers only its own page.");
		}
		String path = Request.getPathInContext(request);
		if (guarded.stream().anyMatch(path::startsWith)) {
			Fields query = Request.extractQueryParameters(request);
			if (!token.equals(query.getValue("token"))) {
				return refuse(request, response, callback, "This studio session needs its token.");
			}
		}
		return super.handle(request, response, callback);
	}

	private static boolean refuse(Request request, Response response, Callback callback, String why) {
		Response.writeError(request, response, callback, HttpStatus.FORBIDDEN_403, why);
		return true;
	}
}

package org.robolanes.studio.launch;

import java.io.IOException;
import java.io.InputStream;
import java.util.Map;

import jakarta.servlet.http.HttpServlet;
import jakarta.servlet.http.HttpServletRequest;
import jakarta.servlet.http.HttpServletResponse;

/**
 * The browser client, from this jar's {@code studio-web/}: {@code /} is the page, and the bundle's
 * own files (one folder, no sub-folders) are served by name; nothing else is.
 */
final class ClientServlet extends HttpServlet {

	private static final long serialVersionUID = 1L;

	private static final Map<String, String> TYPES = Map.of("html", "text/html", "js", "text/javascript", "css", "text/css", "ttf",
			"font/ttf", "svg", "image/svg+xml", "png", "image/png");

	@Override
	protected void doGet(HttpServletRequest request, HttpServletResponse response) throws IOException {
		String path = request.getRequestURI();
		String name = path.equals("/") ? "index.html" : path.substring(1);
		String extension = name.contains(".") ? name.substring(name.lastIndexOf('.') + 1) : "";
		if (name.contains("/") || name.contains("\\") || name.startsWith(".") || !TYPES.containsKey(extension)) {
			response.sendError(HttpServletResponse.SC_NOT_FOUND);
			return;
		}
		try (InputStream file = ClientServlet.class.getClassLoader().getResourceAsStream("studio-web/" + name)) {
			if (file == null) {
				response.sendError(HttpServletResponse.SC_NOT_FOUND);
				return;
			}
			response.setContentType(TYPES.get(extension));
			response.setCharacterEncoding("UTF-8");
			response.setHeader("Cache-Control", "no-store");
			response.setHeader("X-Content-Type-Options", "nosniff");
			file.transferTo(response.getOutputStream());
		}
	}
}

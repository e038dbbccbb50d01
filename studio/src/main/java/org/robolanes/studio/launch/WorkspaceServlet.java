package org.robolanes.studio.launch;

import java.io.IOException;
import java.util.stream.Collectors;

import jakarta.servlet.http.HttpServlet;
import jakarta.servlet.http.HttpServletRequest;
import jakarta.servlet.http.HttpServletResponse;

/** {@code GET /api/files}: the sequence files of the workspace, as a JSON object for the file list page. */
final class WorkspaceServlet extends HttpServlet {

	private static final long serialVersionUID = 1L;

	private final transient StudioWorkspace workspace;

	WorkspaceServlet(StudioWorkspace workspace) {
		this.workspace = workspace;
	}

	@Override
	protected void doGet(HttpServletRequest request, HttpServletResponse response) throws IOException {
		response.setContentType("application/json");
		response.setCharacterEncoding("UTF-8");
		response.setHeader("Cache-Control", "no-store");
		String list = workspace.sequences().stream().map(WorkspaceServlet::quote).collect(Collectors.joining(", ", "[", "]"));
		response.getWriter().write("{\"root\": " + quote(workspace.root().toString()) + ", \"files\": " + list + "}");
	}

	private static String quote(String text) {
		return "\"" + text.replace("\\", "\\\\").replace("\"", "\\\"") + "\"";
	}
}

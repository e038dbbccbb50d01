package org.robolanes.cli;

import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;

import org.eclipse.lsp4j.InitializeParams;
import org.eclipse.lsp4j.InitializeResult;
import org.eclipse.lsp4j.WorkspaceFolder;
import org.eclipse.xtext.ide.server.LanguageServerImpl;

/**
 * Xtext's language server, for clients that open a file without naming a workspace (Neovim without a
 * root directory, for one): Xtext would fail on the missing root, or build nothing. Such a client gets
 * the directory the server was started in, which is where an editor starts it.
 */
class RoboLanesLanguageServer extends LanguageServerImpl {

	@Override
	public CompletableFuture<InitializeResult> initialize(InitializeParams params) {
		boolean noFolders = params.getWorkspaceFolders() == null || params.getWorkspaceFolders().isEmpty();
		@SuppressWarnings("deprecation")
		boolean noRoot = params.getRootUri() == null && params.getRootPath() == null;
		if (noFolders && noRoot) {
			String workingDirectory = Path.of("").toAbsolutePath().toUri().toString();
			params.setRootUri(workingDirectory);
			params.setWorkspaceFolders(List.of(new WorkspaceFolder(workingDirectory, "")));
		}
		return super.initialize(params);
	}
}

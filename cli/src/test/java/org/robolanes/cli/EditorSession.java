package org.robolanes.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.channels.Channels;
import java.nio.channels.Pipe;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import java.util.function.Supplier;

import org.eclipse.lsp4j.ClientCapabilities;
import org.eclipse.lsp4j.Diagnostic;
import org.eclipse.lsp4j.DidChangeTextDocumentParams;
import org.eclipse.lsp4j.DidCloseTextDocumentParams;
import org.eclipse.lsp4j.DidOpenTextDocumentParams;
import org.eclipse.lsp4j.DocumentSymbolCapabilities;
import org.eclipse.lsp4j.InitializeParams;
import org.eclipse.lsp4j.InitializeResult;
import org.eclipse.lsp4j.InitializedParams;
import org.eclipse.lsp4j.MessageActionItem;
import org.eclipse.lsp4j.MessageParams;
import org.eclipse.lsp4j.Position;
import org.eclipse.lsp4j.PublishDiagnosticsParams;
import org.eclipse.lsp4j.RegistrationParams;
import org.eclipse.lsp4j.ShowMessageRequestParams;
import org.eclipse.lsp4j.TextDocumentClientCapabilities;
import org.eclipse.lsp4j.TextDocumentContentChangeEvent;
import org.eclipse.lsp4j.TextDocumentIdentifier;
import org.eclipse.lsp4j.TextDocumentItem;
import org.eclipse.lsp4j.VersionedTextDocumentIdentifier;
import org.eclipse.lsp4j.WorkspaceClientCapabilities;
import org.eclipse.lsp4j.WorkspaceFolder;
import org.eclipse.lsp4j.launch.LSPLauncher;
import org.eclipse.lsp4j.services.LanguageClient;
import org.eclipse.lsp4j.services.LanguageServer;

/**
 * An editor connected to {@code robolanes lsp}. The command runs in-process through {@link Main},
 * exactly as {@code java -jar robolanes.jar lsp} runs it, only on pipes instead of standard input and
 * output.
 */
final class EditorSession implements AutoCloseable {

	static final long TIMEOUT_SECONDS = 120;

	private final LanguageServer server;
	private final Diagnostics diagnostics;
	private final CompletableFuture<Integer> exitCode;
	private final Supplier<String> err;
	private final InitializeResult initialized;

	private EditorSession(LanguageServer server, Diagnostics diagnostics, CompletableFuture<Integer> exitCode, Supplier<String> err,
			InitializeResult initialized) {
		this.server = server;
		this.diagnostics = diagnostics;
		this.exitCode = exitCode;
		this.err = err;
		this.initialized = initialized;
	}

	/**
	 * Runs the command in-process and initializes it as VS Code does: {@code workspace} as the only
	 * workspace folder, and as root for servers that know no folders.
	 */
	static EditorSession open(Path workspace) throws Exception {
		Pipe toServer = Pipe.open();
		Pipe toClient = Pipe.open();
		ByteArrayOutputStream err = new ByteArrayOutputStream();
		Main main = new Main(Channels.newInputStream(toServer.source()), new PrintStream(Channels.newOutputStream(toClient.sink()), true),
				new PrintStream(err, true, StandardCharsets.UTF_8));
		CompletableFuture<Integer> exitCode = CompletableFuture.supplyAsync(() -> main.run("lsp"), Executors.newSingleThreadExecutor());
		InitializeParams params = new InitializeParams();
		params.setRootUri(uri(workspace));
		params.setWorkspaceFolders(List.of(new WorkspaceFolder(uri(workspace), "examples")));
		return connect(Channels.newInputStream(toClient.source()), Channels.newOutputStream(toServer.sink()), exitCode,
				() -> err.toString(StandardCharsets.UTF_8), params);
	}

	/**
	 * Starts {@code robolanes lsp} as a process in {@code folder}, speaking over its standard input and
	 * output, and initializes it without naming any folder (as Neovim does without a root directory).
	 */
	static EditorSession startWithoutFolder(Path folder) throws Exception {
		Path err = Files.createTempFile("robolanes-lsp", ".err");
		Process process = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-cp",
				System.getProperty("java.class.path"), Main.class.getName(), "lsp").directory(folder.toFile()).redirectError(err.toFile()).start();
		Supplier<String> errText = () -> {
			try {
				return Files.readString(err);
			} catch (IOException unreadable) {
				return unreadable.toString();
			}
		};
		return connect(process.getInputStream(), process.getOutputStream(), process.onExit().thenApply(Process::exitValue), errText,
				new InitializeParams());
	}

	private static EditorSession connect(InputStream fromServer, OutputStream toServer, CompletableFuture<Integer> exitCode,
			Supplier<String> err, InitializeParams params) throws Exception {
		Diagnostics diagnostics = new Diagnostics();
		var launcher = LSPLauncher.createClientLauncher(diagnostics, fromServer, toServer);
		launcher.startListening();
		LanguageServer server = launcher.getRemoteProxy();
		WorkspaceClientCapabilities workspaceCapabilities = new WorkspaceClientCapabilities();
		workspaceCapabilities.setWorkspaceFolders(true);
		TextDocumentClientCapabilities textDocument = new TextDocumentClientCapabilities();
		DocumentSymbolCapabilities symbols = new DocumentSymbolCapabilities();
		symbols.setHierarchicalDocumentSymbolSupport(true);
		textDocument.setDocumentSymbol(symbols);
		params.setCapabilities(new ClientCapabilities(workspaceCapabilities, textDocument, null));
		InitializeResult initialized = server.initialize(params).get(TIMEOUT_SECONDS, TimeUnit.SECONDS);
		server.initialized(new InitializedParams());
		return new EditorSession(server, diagnostics, exitCode, err, initialized);
	}

	LanguageServer server() {
		return server;
	}

	InitializeResult initialized() {
		return initialized;
	}

	/** Opens the file as an editor does, with its text from disk, and waits for its diagnostics. */
	List<Diagnostic> openAndAwaitDiagnostics(Path file) throws Exception {
		return openAndAwaitDiagnostics(file, Files.readString(file));
	}

	/** Opens the file with the given text, and waits for the diagnostics the server publishes then. */
	List<Diagnostic> openAndAwaitDiagnostics(Path file, String text) throws Exception {
		CompletableFuture<List<Diagnostic>> next = diagnostics.next(uri(file));
		String languageId = ModelFiles.extensionOf(file);
		server.getTextDocumentService().didOpen(new DidOpenTextDocumentParams(new TextDocumentItem(uri(file), languageId, 1, text)));
		return next.get(TIMEOUT_SECONDS, TimeUnit.SECONDS);
	}

	/**
	 * Replaces the open file's text as an editor does, and waits for diagnostics of {@code awaited} that
	 * {@code expected} accepts: publications of its earlier state may still be under way.
	 */
	List<Diagnostic> changeAndAwaitDiagnostics(Path file, String text, int version, Path awaited, Predicate<List<Diagnostic>> expected)
			throws Exception {
		CompletableFuture<List<Diagnostic>> next = diagnostics.next(uri(awaited), expected);
		server.getTextDocumentService().didChange(new DidChangeTextDocumentParams(new VersionedTextDocumentIdentifier(uri(file), version),
				List.of(new TextDocumentContentChangeEvent(text))));
		return next.get(TIMEOUT_SECONDS, TimeUnit.SECONDS);
	}

	/** Closes the file as an editor does when its tab is closed. */
	void close(Path file) {
		server.getTextDocumentService().didClose(new DidCloseTextDocumentParams(document(file)));
	}

	/** What the server wrote to standard error so far. */
	String err() {
		return err.get();
	}

	/** Shuts the server down as an editor does, and returns the command's exit code. */
	int shutDown() throws Exception {
		server.shutdown().get(TIMEOUT_SECONDS, TimeUnit.SECONDS);
		server.exit();
		return exitCode.get(TIMEOUT_SECONDS, TimeUnit.SECONDS);
	}

	/** Sends exit without shutdown first, as a crashing editor might; returns the command's exit code. */
	int exitWithoutShutdown() throws Exception {
		server.exit();
		return exitCode.get(TIMEOUT_SECONDS, TimeUnit.SECONDS);
	}

	@Override
	public void close() throws Exception {
		if (!exitCode.isDone()) {
			assertEquals(Main.OK, shutDown(), err());
		}
	}

	static String uri(Path path) {
		return path.toAbsolutePath().normalize().toUri().toString();
	}

	static TextDocumentIdentifier document(Path file) {
		return new TextDocumentIdentifier(uri(file));
	}

	static Position at(int line, int character) {
		return new Position(line, character);
	}

	/** The client's side: it keeps what the server publishes, and answers what it asks. */
	private static final class Diagnostics implements LanguageClient {

		private final Map<String, Awaited> awaited = new ConcurrentHashMap<>();

		private record Awaited(CompletableFuture<List<Diagnostic>> diagnostics, Predicate<List<Diagnostic>> accepted) {
		}

		/** The diagnostics of the next publication for the file. */
		CompletableFuture<List<Diagnostic>> next(String uri) {
			return next(uri, any -> true);
		}

		/** The diagnostics of the next publication for the file that {@code accepted} accepts. */
		CompletableFuture<List<Diagnostic>> next(String uri, Predicate<List<Diagnostic>> accepted) {
			CompletableFuture<List<Diagnostic>> next = new CompletableFuture<>();
			awaited.put(uri, new Awaited(next, accepted));
			return next;
		}

		@Override
		public void publishDiagnostics(PublishDiagnosticsParams published) {
			String uri = normalized(published.getUri());
			Awaited waiting = awaited.get(uri);
			if (waiting != null && waiting.accepted().test(published.getDiagnostics()) && awaited.remove(uri, waiting)) {
				waiting.diagnostics().complete(published.getDiagnostics());
			}
		}

		private static String normalized(String uri) {
			return Path.of(java.net.URI.create(uri)).toUri().toString();
		}

		@Override
		public CompletableFuture<Void> registerCapability(RegistrationParams params) {
			return CompletableFuture.completedFuture(null);
		}

		@Override
		public void telemetryEvent(Object object) {
		}

		@Override
		public void showMessage(MessageParams message) {
		}

		@Override
		public CompletableFuture<MessageActionItem> showMessageRequest(ShowMessageRequestParams request) {
			return CompletableFuture.completedFuture(null);
		}

		@Override
		public void logMessage(MessageParams message) {
		}
	}

	/** A copy of the shipped examples in {@code folder}, for a workspace the tests may change. */
	static Path copyOfExamples(Path folder) throws IOException {
		Path examples = Path.of("examples");
		try (var files = Files.walk(examples)) {
			for (Path source : files.toList()) {
				Path target = folder.resolve(examples.relativize(source).toString());
				if (Files.isDirectory(source)) {
					Files.createDirectories(target);
				} else {
					Files.copy(source, target);
				}
			}
		}
		return folder;
	}
}

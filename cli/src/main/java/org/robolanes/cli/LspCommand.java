package org.robolanes.cli;

import java.io.InputStream;
import java.io.OutputStream;
import java.io.PrintStream;
import java.util.List;

/**
 * {@code robolanes lsp}: the language server of both languages, speaking LSP on standard input and
 * output until the client sends {@code exit} or closes the input. The exit code is the one LSP asks
 * for: 0 after a {@code shutdown} request, 1 without one.
 */
final class LspCommand {

	private final InputStream in;
	private final OutputStream out;
	private final PrintStream err;

	LspCommand(InputStream in, OutputStream out, PrintStream err) {
		this.in = in;
		this.out = out;
		this.err = err;
	}

	int run(List<String> arguments) {
		// Many clients pass --stdio, the usual name for the only transport this server has.
		if (!arguments.isEmpty() && !arguments.equals(List.of("--stdio"))) {
			throw new UsageException("lsp takes no arguments but --stdio: an editor starts it and speaks the Language Server"
					+ " Protocol on its standard input and output.");
		}
		PrintStream standardOutput = System.out;
		// The protocol owns the output: a library printing to System.out would corrupt it.
		System.setOut(err);
		try (ServerLog log = ServerLog.to(err)) {
			return LanguageServerSession.start(in, out).awaitExit();
		} catch (InterruptedException stopped) {
			Thread.currentThread().interrupt();
			return Main.OK;
		} finally {
			System.setOut(standardOutput);
		}
	}
}

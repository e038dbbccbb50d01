package org.robolanes.cli;

import java.io.InputStream;
import java.io.OutputStream;
import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Unmatched;

/**
 * {@code robolanes lsp}: the language server of both languages, speaking LSP on standard input and
 * output until the client sends {@code exit} or closes the input. The exit code is the one LSP asks
 * for: 0 after a {@code shutdown} request, 1 without one.
 */
@Command(name = "lsp", description = { "Serve both languages to an editor (the Language Server Protocol).",
		"Speaks LSP on standard input and output: diagnostics, completion, hover, definitions, symbols, formatting, colouring." })
final class LspCommand implements Callable<Integer> {

	/** Many clients pass it: the usual name of the only transport this server has. */
	@Option(names = "--stdio", description = "speak LSP on standard input and output (the only transport; accepted as editors pass it)")
	private boolean stdio;

	@Unmatched
	private List<String> unmatched = new ArrayList<>();

	@Mixin
	private HelpOption help;

	private final InputStream in;
	private final OutputStream out;
	private final PrintStream err;

	LspCommand(Console console) {
		this.in = console.in();
		this.out = console.out();
		this.err = console.err();
	}

	@Override
	public Integer call() {
		if (!unmatched.isEmpty()) {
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

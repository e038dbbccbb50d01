package org.robolanes.cli;

import java.io.InputStream;
import java.io.PrintStream;
import java.util.Arrays;
import java.util.List;

/**
 * {@code robolanes COMMAND ...}: the RoboLanes command line. Exit codes: 0 success, 1 the models have
 * errors, 2 a usage or I/O problem, 3 an internal error. Problems are reported as sentences, never
 * as stack traces (set ROBOLANES_DEBUG=1 to see those).
 */
public final class Main {

	static final int OK = 0;
	static final int MODEL_ERRORS = 1;
	static final int USAGE = 2;
	static final int INTERNAL = 3;

	private static final String USAGE_TEXT = """
			Usage: robolanes COMMAND [ARGUMENTS]

			Commands:
			  validate FILE|DIR... [--format text|json]
			      Check robot classes (.robotclass) and sequences (.lanes); a folder means every
			      RoboLanes file under it. Prints path:line:column: severity: message [code].
			  generate FILE.lanes --target NAME|DIR -o DIR [--dry-run] [--check] [--trust-templates] [--target-path DIR]...
			      Validate the sequence, then generate code for it with a target's templates.
			      Nothing is written unless all of it could be generated. --check then runs the
			      target's toolchain check (e.g. nbc for nxc) on the generated code. A target that
			      is not built in runs only with --trust-templates: its templates can run any code.
			  studio [--port N] FILE.lanes|DIR
			      Open the lane editor in your browser: a server on 127.0.0.1 prints the URL.
			  render FILE.lanes -o OUT.svg
			      Draw the sequence's lanes as an SVG picture, with the lane editor's layout.
			  simulate FILE.lanes [--runs N] [--seed S] [--iterations K] [--gantt OUT.svg|OUT.html] [--format text|json]
			      How long the sequence takes, before it runs: schedule, critical path, slack, bounds,
			      and with --runs a Monte Carlo distribution of the makespan.
			  targets [--target-path DIR]...
			      List the built-in targets and those in the target path (also $ROBOLANES_TARGET_PATH).
			  lsp [--stdio]
			      Serve both languages to an editor: the Language Server Protocol on standard input
			      and output (diagnostics, completion, hover, definitions, symbols, formatting, colouring).

			Exit codes: 0 no errors, 1 errors in the models, 2 usage or I/O problem.
			""";

	private final InputStream in;
	private final PrintStream out;
	private final PrintStream err;

	Main(InputStream in, PrintStream out, PrintStream err) {
		this.in = in;
		this.out = out;
		this.err = err;
	}

	public static void main(String[] args) {
		System.exit(new Main(System.in, System.out, System.err).run(args));
	}

	int run(String... args) {
		if (args.length == 0 || List.of("-h", "--help", "help").contains(args[0])) {
			(args.length == 0 ? err : out).print(USAGE_TEXT);
			return args.length == 0 ? USAGE : OK;
		}
		List<String> arguments = Arrays.asList(args).subList(1, args.length);
		try {
			return switch (args[0]) {
				case "validate" -> new ValidateCommand(out).run(arguments);
				case "generate" -> new GenerateCommand(out, err).run(arguments);
				case "targets" -> new TargetsCommand(out).run(arguments);
				case "render" -> new RenderCommand(out).run(arguments);
				case "simulate" -> new SimulateCommand(out, err).run(arguments);
				case "studio" -> new StudioCommand(out).run(arguments);
				case "lsp" -> new LspCommand(in, out, err).run(arguments);
				default -> throw new UsageException("Unknown command '" + args[0] + "'. Run 'robolanes --help' for the commands.");
			};
		} catch (UsageException problem) {
			err.println("robolanes: " + problem.getMessage());
			return USAGE;
		} catch (RuntimeException | LinkageError bug) {
			err.println("robolanes: internal error: " + bug + ". Please report it, with the input that caused it"
					+ " (run with ROBOLANES_DEBUG=1 for details).");
			if (System.getenv("ROBOLANES_DEBUG") != null) {
				bug.printStackTrace(err);
			}
			return INTERNAL;
		}
	}
}

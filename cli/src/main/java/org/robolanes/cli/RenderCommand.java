package org.robolanes.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;

import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.xtext.resource.XtextResource;
import org.robolanes.Sequence;
import org.robolanes.studio.files.AtomicFile;
import org.robolanes.render.LaneSvg;

/** {@code robolanes render FILE.lanes -o OUT.svg}: the lane picture of a sequence, with the editor's layout. */
final class RenderCommand {

	private final PrintStream out;

	RenderCommand(PrintStream out) {
		this.out = out;
	}

	int run(List<String> arguments) {
		Arguments options = Arguments.parse(arguments, List.of("-o", "--output"), List.of());
		if (options.positional().size() != 1) {
			throw new UsageException("Name exactly one .lanes file to draw.");
		}
		String output = options.value("-o").orElseGet(() -> options.required("--output", "Name the picture to write with -o OUT.svg."));
		Path file = ModelFiles.collect(options.positional()).get(0);
		if (!"lanes".equals(ModelFiles.extensionOf(file))) {
			throw new UsageException(file + ": lane pictures are drawn from sequences (.lanes files).");
		}
		Path target = Path.of(output);
		if (Files.isDirectory(target)) {
			throw new UsageException(target + " is a folder; name the .svg file to write.");
		}
		Resource resource = ModelSet.load(List.of(file)).resource(file);
		// A picture of half-parsed text would mislead; other errors are drawn (that is what reviews are for).
		boolean syntaxErrors = resource instanceof XtextResource text && text.getParseResult() != null && text.getParseResult().hasSyntaxErrors();
		if (syntaxErrors || resource.getContents().isEmpty() || !(resource.getContents().get(0) instanceof Sequence sequence)) {
			throw new UsageException(file + ": does not read as a sequence; 'robolanes validate " + file + "' says where it goes wrong.");
		}
		try {
			AtomicFile.write(target, LaneSvg.render(sequence));
		} catch (NoSuchFileException missingFolder) {
			throw new UsageException("Cannot write " + target + ": its folder does not exist.");
		} catch (AccessDeniedException denied) {
			throw new UsageException("Cannot write " + target + ": permission denied.");
		} catch (IOException e) {
			throw new UsageException("Cannot write " + target + ": " + e.getMessage());
		}
		out.println("Wrote the lane picture of " + sequence.getName() + " to " + target + ".");
		return Main.OK;
	}
}

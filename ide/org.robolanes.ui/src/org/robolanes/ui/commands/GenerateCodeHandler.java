package org.robolanes.ui.commands;

import java.util.List;
import java.util.stream.Collectors;

import org.eclipse.core.commands.AbstractHandler;
import org.eclipse.core.commands.ExecutionEvent;
import org.eclipse.core.resources.IFolder;
import org.eclipse.core.resources.IResource;
import org.eclipse.core.runtime.CoreException;
import org.eclipse.jface.dialogs.MessageDialog;
import org.eclipse.jface.window.Window;
import org.eclipse.swt.widgets.Shell;
import org.eclipse.ui.handlers.HandlerUtil;
import org.robolanes.generator.CodeGenerator;
import org.robolanes.generator.GenerationException;
import org.robolanes.generator.Target;
import org.robolanes.generator.Targets;

/**
 * "Generate code…" on a sequence: refuses while it has errors (as {@code robolanes generate} does),
 * asks for a target and an output folder in the project, generates, and refreshes that folder.
 */
public class GenerateCodeHandler extends AbstractHandler {

	public static final String TITLE = "Generate code";

	@Override
	public Object execute(ExecutionEvent event) {
		Shell shell = HandlerUtil.getActiveShell(event);
		try {
			SequenceFile sequence = SequenceFile.read(SelectedSequence.of(event));
			if (!sequence.errors().isEmpty()) {
				throw new CommandProblem("Not generating: " + sequence.file().getName() + " has errors; fix them first.\n\n"
						+ sequence.errors().stream().map(issue -> "line " + issue.getLineNumber() + ": " + issue.getMessage())
								.collect(Collectors.joining("\n")));
			}
			List<Target> targets = Targets.builtIn();
			GenerateCodeDialog dialog = new GenerateCodeDialog(shell, sequence.file(), targets);
			if (dialog.open() != Window.OK) {
				return null;
			}
			IFolder folder = dialog.outputFolder();
			CodeGenerator.Result result = new CodeGenerator().generate(sequence.sequence(), dialog.target(), folder.getLocation().toFile().toPath(), false);
			folder.getProject().refreshLocal(IResource.DEPTH_INFINITE, null);
			MessageDialog.openInformation(shell, TITLE, "Generated " + result.files().size() + " files for target "
					+ dialog.target().name() + " in " + folder.getFullPath() + ".");
		} catch (CommandProblem problem) {
			MessageDialog.openError(shell, TITLE, problem.getMessage());
		} catch (GenerationException failed) {
			MessageDialog.openError(shell, TITLE, String.join("\n", failed.problems()) + "\n\nNothing was written.");
		} catch (CoreException refresh) {
			MessageDialog.openError(shell, TITLE, "The files were generated, but the workspace could not be refreshed: "
					+ refresh.getStatus().getMessage() + " Refresh the project (F5).");
		}
		return null;
	}
}

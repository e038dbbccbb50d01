package org.robolanes.ui.commands;

import java.util.List;

import org.eclipse.core.resources.IFile;
import org.eclipse.emf.common.util.URI;
import org.eclipse.emf.common.util.WrappedException;
import org.eclipse.emf.ecore.resource.Resource;
import org.eclipse.xtext.diagnostics.Severity;
import org.eclipse.xtext.resource.XtextResource;
import org.eclipse.xtext.resource.XtextResourceSet;
import org.eclipse.xtext.util.CancelIndicator;
import org.eclipse.xtext.validation.CheckMode;
import org.eclipse.xtext.validation.IResourceValidator;
import org.eclipse.xtext.validation.Issue;
import org.robolanes.Sequence;
import org.robolanes.ui.languages.RoboLanesLanguages;

/** A saved .lanes file read for a command, with its errors, as {@code robolanes generate} and {@code render} read it. */
record SequenceFile(IFile file, Sequence sequence, List<Issue> errors) {

	/** Reads the file; a sequence that does not parse is refused with a message that says what to do. */
	static SequenceFile read(IFile file) throws CommandProblem {
		if (!RoboLanesLanguages.LANES.equals(file.getFileExtension()) || file.getLocation() == null) {
			throw new CommandProblem(file.getName() + " is not a sequence: select a .lanes file in the workspace.");
		}
		XtextResourceSet resourceSet = RoboLanesLanguages.injector(RoboLanesLanguages.LANES).getInstance(XtextResourceSet.class);
		Resource resource;
		try {
			resource = resourceSet.getResource(URI.createFileURI(file.getLocation().toOSString()), true);
		} catch (WrappedException unreadable) {
			Throwable cause = unreadable.getCause() == null ? unreadable : unreadable.getCause();
			throw new CommandProblem(file.getFullPath() + " cannot be read (" + cause.getMessage() + ").");
		}
		boolean syntaxErrors = resource instanceof XtextResource text && text.getParseResult() != null && text.getParseResult().hasSyntaxErrors();
		if (syntaxErrors || resource.getContents().isEmpty() || !(resource.getContents().get(0) instanceof Sequence sequence)) {
			throw new CommandProblem(file.getFullPath() + " does not read as a sequence; the Problems view says where it goes wrong.");
		}
		IResourceValidator validator = ((XtextResource) resource).getResourceServiceProvider().getResourceValidator();
		List<Issue> errors = validator.validate(resource, CheckMode.ALL, CancelIndicator.NullImpl).stream()
				.filter(issue -> issue.getSeverity() == Severity.ERROR).toList();
		return new SequenceFile(file, sequence, errors);
	}
}

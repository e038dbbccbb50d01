package org.robolanes.ui.builder;

import java.util.List;
import java.util.Map;

import org.eclipse.core.resources.IFile;
import org.eclipse.core.resources.IMarker;
import org.eclipse.core.resources.IResource;
import org.eclipse.core.runtime.CoreException;
import org.eclipse.xtext.diagnostics.Severity;
import org.eclipse.xtext.validation.Issue;

/**
 * RoboLanes problem markers: one per diagnostic, at its text range, with the issue code of
 * {@code robolanes validate} (e.g. {@code forbidden-overlap}) in the attribute {@link #CODE}.
 */
public final class ProblemMarkers {

	public static final String TYPE = "org.robolanes.ui.problem";
	/** The marker attribute holding the issue code. */
	public static final String CODE = "code";

	private ProblemMarkers() {
	}

	/** Replaces the file's RoboLanes markers by these issues, plus one for a problem reading it (if not null). */
	static void replace(IFile file, List<Issue> issues, String unreadable) throws CoreException {
		file.deleteMarkers(TYPE, true, IResource.DEPTH_ZERO);
		for (Issue issue : issues) {
			if (issue.getSeverity() == Severity.IGNORE) {
				continue;
			}
			int start = issue.getOffset() == null ? 0 : issue.getOffset();
			int length = issue.getLength() == null ? 0 : issue.getLength();
			file.createMarker(TYPE, Map.of(
					IMarker.MESSAGE, issue.getMessage(),
					IMarker.SEVERITY, severity(issue.getSeverity()),
					IMarker.LINE_NUMBER, issue.getLineNumber() == null ? 1 : issue.getLineNumber(),
					IMarker.CHAR_START, start,
					IMarker.CHAR_END, start + length,
					CODE, issue.getCode() == null ? "" : issue.getCode()));
		}
		if (unreadable != null) {
			file.createMarker(TYPE, Map.of(IMarker.MESSAGE, file.getName() + ": " + unreadable, IMarker.SEVERITY, IMarker.SEVERITY_ERROR));
		}
	}

	static void clear(IResource resource) throws CoreException {
		resource.deleteMarkers(TYPE, true, IResource.DEPTH_INFINITE);
	}

	private static int severity(Severity severity) {
		return switch (severity) {
			case ERROR -> IMarker.SEVERITY_ERROR;
			case WARNING -> IMarker.SEVERITY_WARNING;
			default -> IMarker.SEVERITY_INFO;
		};
	}
}

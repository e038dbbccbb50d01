package org.robolanes.lanes.ide.quickfix;

import java.util.List;
import java.util.Set;

import org.eclipse.lsp4j.Diagnostic;
import org.eclipse.xtext.EcoreUtil2;
import org.eclipse.xtext.ide.editor.quickfix.DiagnosticResolution;
import org.eclipse.xtext.ide.editor.quickfix.DiagnosticResolutionAcceptor;
import org.eclipse.xtext.ide.editor.quickfix.IQuickFixProvider;
import org.eclipse.xtext.ide.editor.quickfix.ISemanticModification;
import org.eclipse.xtext.ide.server.codeActions.ICodeActionService2.Options;
import org.robolanes.Action;
import org.robolanes.Sequence;
import org.robolanes.analysis.IssueCodes;

import com.google.gson.JsonArray;
import com.google.inject.Inject;
import com.google.inject.Provider;

/**
 * The fixes the messages name: "Add 'after first' to 'second'" for actions that must be ordered (on
 * one resource, in a forbidden overlap, a data race, a read before any write), and "Remove 'after
 * stop' from 'drop'" for a redundant dependency. The diagnostic's data names both actions, the one to
 * change first. The model is changed and Xtext's change serializer writes only that change.
 */
public class DependencyQuickFixes implements IQuickFixProvider {

	private static final Set<String> ORDERING = Set.of(IssueCodes.UNORDERED_ON_RESOURCE, IssueCodes.FORBIDDEN_OVERLAP, IssueCodes.DATA_RACE,
			IssueCodes.UNINITIALIZED_VARIABLE);

	@Inject
	private Provider<DiagnosticResolutionAcceptor> acceptors;

	@Override
	public boolean handlesDiagnostic(Diagnostic diagnostic) {
		String code = diagnostic.getCode() == null ? null : diagnostic.getCode().getLeft();
		return (ORDERING.contains(code) || IssueCodes.REDUNDANT_DEPENDENCY.equals(code)) && actionNames(diagnostic).size() == 2;
	}

	@Override
	public List<DiagnosticResolution> getResolutions(Options options, Diagnostic diagnostic) {
		DiagnosticResolutionAcceptor acceptor = acceptors.get();
		if (handlesDiagnostic(diagnostic)) {
			String changed = actionNames(diagnostic).get(0);
			String other = actionNames(diagnostic).get(1);
			if (IssueCodes.REDUNDANT_DEPENDENCY.equals(diagnostic.getCode().getLeft())) {
				// A dependency listed twice goes at its second mention; the first stays where it was written.
				acceptor.accept("Remove 'after " + other + "' from '" + changed + "'",
						onActions(changed, other, (action, predecessor) -> action.getAfter().remove(action.getAfter().lastIndexOf(predecessor))));
			} else {
				acceptor.accept("Add 'after " + other + "' to '" + changed + "'",
						onActions(changed, other, (action, predecessor) -> action.getAfter().add(predecessor)));
			}
		}
		return acceptor.getDiagnosticResolutions(options, diagnostic);
	}

	private static ISemanticModification onActions(String changed, String other, ActionChange change) {
		// The element is where the diagnostic starts (a name, a reference); only its sequence matters.
		return (diagnostic, element) -> context -> {
			Sequence sequence = EcoreUtil2.getContainerOfType(context, Sequence.class);
			Action action = sequence == null ? null : named(sequence, changed);
			Action predecessor = sequence == null ? null : named(sequence, other);
			if (action != null && predecessor != null) {
				change.apply(action, predecessor);
			}
		};
	}

	private static Action named(Sequence sequence, String name) {
		return sequence.getActions().stream().filter(action -> name.equals(action.getName())).findFirst().orElse(null);
	}

	/** The data of a diagnostic: as the server sent it, or as JSON when the client sends it back. */
	private static List<String> actionNames(Diagnostic diagnostic) {
		Object data = diagnostic.getData();
		if (data instanceof JsonArray array) {
			return array.asList().stream().map(element -> element.isJsonPrimitive() ? element.getAsString() : "").toList();
		}
		if (data instanceof String[] strings) {
			return List.of(strings);
		}
		return List.of();
	}

	private interface ActionChange {
		void apply(Action action, Action predecessor);
	}
}

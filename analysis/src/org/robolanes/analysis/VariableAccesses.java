package org.robolanes.analysis;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.eclipse.emf.common.util.TreeIterator;
import org.eclipse.emf.ecore.EObject;
import org.robolanes.Action;
import org.robolanes.Argument;
import org.robolanes.Variable;
import org.robolanes.VariableReference;

/**
 * Which variables an action reads and writes. An action reads every variable named in its arguments
 * (also through a field, {@code pose.x}, or inside a struct literal) when it starts, and writes its
 * result variable when it finishes.
 */
public final class VariableAccesses {

	private VariableAccesses() {
	}

	/** The variables an action reads, each with the first place it is named, in argument order. */
	public static Map<Variable, VariableReference> reads(Action action) {
		Map<Variable, VariableReference> reads = new LinkedHashMap<>();
		for (Argument argument : action.getArguments()) {
			for (VariableReference reference : references(argument)) {
				Variable variable = reference.getVariable();
				if (variable != null && !variable.eIsProxy()) {
					reads.putIfAbsent(variable, reference);
				}
			}
		}
		return reads;
	}

	/** The variable an action writes, or {@code null}. */
	public static Variable write(Action action) {
		Variable result = action.getResult();
		return result == null || result.eIsProxy() ? null : result;
	}

	/** Every variable reference inside an object, in document order. */
	public static List<VariableReference> references(EObject root) {
		List<VariableReference> references = new ArrayList<>();
		if (root instanceof VariableReference reference) {
			references.add(reference);
		}
		for (TreeIterator<EObject> contents = root.eAllContents(); contents.hasNext();) {
			if (contents.next() instanceof VariableReference reference) {
				references.add(reference);
			}
		}
		return references;
	}
}

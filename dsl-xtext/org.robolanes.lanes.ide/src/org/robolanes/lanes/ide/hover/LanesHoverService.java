package org.robolanes.lanes.ide.hover;

import java.util.stream.Collectors;

import org.eclipse.emf.ecore.EObject;
import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.Repeat;
import org.robolanes.Sequence;
import org.robolanes.Variable;
import org.robolanes.edit.Labels;
import org.robolanes.analysis.timing.ActionDurations;
import org.robolanes.robotclass.ide.hover.RobotClassHoverService;

/**
 * Hovers in sequences: a variable with its type and initial value, an action with its call, its
 * duration and the signature of what it calls, and everything of the robot class a sequence names.
 */
public class LanesHoverService extends RobotClassHoverService {

	private static final String DEFAULT_DURATION = "\n// no duration declared: timing assumes " + Labels.decimal(ActionDurations.DEFAULT_SECONDS)
			+ " s";

	@Override
	protected String declaration(EObject element) {
		if (element instanceof Variable variable) {
			return "var " + Labels.variable(variable);
		}
		if (element instanceof Action action) {
			return action.getName() + ": " + Labels.qualifiedCall(action) + durationClause(action.getDuration()) + after(action)
					+ calls(action.getDefinition()) + (ActionDurations.declared(action) == null ? DEFAULT_DURATION : "");
		}
		if (element instanceof Sequence sequence) {
			return "sequence " + sequence.getName() + " for " + (sequence.getRobotClass() == null || sequence.getRobotClass().eIsProxy()
					? "?" : sequence.getRobotClass().getName()) + repeat(sequence.getRepeat());
		}
		return super.declaration(element);
	}

	private static String after(Action action) {
		return action.getAfter().isEmpty() ? ""
				: " after " + action.getAfter().stream().map(a -> a.eIsProxy() ? "?" : a.getName()).collect(Collectors.joining(", "));
	}

	private static String calls(ActionDefinition definition) {
		return definition == null || definition.eIsProxy() ? ""
				: "\n// calls " + Labels.qualifiedSignature(definition) + durationClause(definition.getDuration());
	}

	private static String repeat(Repeat repeat) {
		if (repeat == null) {
			return "";
		}
		return repeat.isForever() ? " repeat" : " repeat " + repeat.getCount() + " times";
	}
}

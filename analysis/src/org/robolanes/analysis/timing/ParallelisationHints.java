package org.robolanes.analysis.timing;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.robolanes.Action;
import org.robolanes.Variable;
import org.robolanes.VariableReference;
import org.robolanes.analysis.Exclusions;
import org.robolanes.analysis.VariableAccesses;

/**
 * Dependencies on the critical path that nothing requires: the two actions use different resources,
 * may overlap (no exclusion between them), and share no variable that one of them writes. Dropping
 * such an {@code after} lets them run in parallel, which may shorten the run; whether the robot
 * really allows it is the programmer's call (an order can matter for reasons no model states).
 */
public final class ParallelisationHints {

	/** {@code successor after predecessor} could go. */
	public record Hint(Action predecessor, Action successor) {
	}

	private ParallelisationHints() {
	}

	public static List<Hint> of(List<Schedule.Step> criticalPath) {
		List<Hint> hints = new ArrayList<>();
		for (Schedule.Step step : criticalPath) {
			Action predecessor = step.waitedFor();
			Action successor = step.action();
			if (predecessor != null && !step.forResource() && predecessor.getLane() != successor.getLane()
					&& !Exclusions.exclusive(predecessor.getDefinition(), successor.getDefinition()) && !shareWrittenVariable(predecessor, successor)) {
				hints.add(new Hint(predecessor, successor));
			}
		}
		return hints;
	}

	private static boolean shareWrittenVariable(Action a, Action b) {
		Variable writtenByA = VariableAccesses.write(a);
		Variable writtenByB = VariableAccesses.write(b);
		Map<Variable, VariableReference> readByA = VariableAccesses.reads(a);
		Map<Variable, VariableReference> readByB = VariableAccesses.reads(b);
		return writtenByA != null && (writtenByA == writtenByB || readByB.containsKey(writtenByA))
				|| writtenByB != null && readByA.containsKey(writtenByB);
	}
}

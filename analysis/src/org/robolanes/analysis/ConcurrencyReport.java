package org.robolanes.analysis;

import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

import org.robolanes.Action;
import org.robolanes.ResourceComponent;
import org.robolanes.Variable;
import org.robolanes.VariableReference;

/**
 * What {@link ConcurrencyAnalysis} found in one sequence. What concerns pairs of actions comes as one
 * finding per action ({@code second}, where a diagnostic is reported) with the actions declared before
 * it that it conflicts with ({@code earlier}, in file order, never empty; {@code first} is the nearest):
 * n actions in conflict with each other give n - 1 findings, not n(n - 1)/2.
 */
public record ConcurrencyReport(
		List<Cycle> cycles,
		List<ForbiddenOverlap> forbiddenOverlaps,
		List<DataRace> dataRaces,
		List<UninitializedRead> uninitializedReads,
		List<UnorderedOnResource> unorderedOnResource,
		List<RedundantDependency> redundantDependencies) {

	/**
	 * Actions that wait for each other: {@code actions.get(i + 1)} comes after {@code actions.get(i)},
	 * and the first comes after the last. The first is the cycle's action declared earliest.
	 */
	public record Cycle(List<Action> actions) {
	}

	/** An action and those before it that may run at the same time as it although their definitions exclude each other. */
	public record ForbiddenOverlap(List<Action> earlier, Action second) {
		public Action first() {
			return earlier.get(earlier.size() - 1);
		}

		/** What excludes {@code first} and {@code second}. */
		public Exclusions.Declaration declaration() {
			return Exclusions.declaration(first().getDefinition(), second.getDefinition());
		}
	}

	/** A variable that an action and those before it use with no order between them, one of each pair writing it. */
	public record DataRace(Variable variable, List<Action> earlier, Action second, boolean secondWrites) {
		public Action first() {
			return earlier.get(earlier.size() - 1);
		}

		public boolean firstWrites() {
			return VariableAccesses.write(first()) == variable;
		}
	}

	/**
	 * A read of a variable that has no initial value and that no writer is ordered before;
	 * {@code unorderedWriters} are the actions that write it but are not ordered before the reader.
	 */
	public record UninitializedRead(Action reader, VariableReference at, List<Action> unorderedWriters) {
		public Variable variable() {
			return at.getVariable();
		}
	}

	/** An action and those before it on its resource that have no order with it. */
	public record UnorderedOnResource(ResourceComponent resource, List<Action> earlier, Action second) {
		public Action first() {
			return earlier.get(earlier.size() - 1);
		}
	}

	/** {@code action after predecessor}, already implied because {@code predecessor} comes before {@code through}. */
	public record RedundantDependency(Action action, Action predecessor, Action through) {
	}

	/** Actions in a cycle, a forbidden overlap or a data race: the errors a lane diagram draws in red. */
	public Set<Action> actionsInConflict() {
		Set<Action> actions = new LinkedHashSet<>();
		cycles.forEach(cycle -> actions.addAll(cycle.actions()));
		forbiddenOverlaps.forEach(overlap -> {
			actions.addAll(overlap.earlier());
			actions.add(overlap.second());
		});
		dataRaces.forEach(race -> {
			actions.addAll(race.earlier());
			actions.add(race.second());
		});
		return actions;
	}
}

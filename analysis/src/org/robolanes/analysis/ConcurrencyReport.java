package org.robolanes.analysis;

import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

import org.robolanes.Action;
import org.robolanes.ResourceComponent;
import org.robolanes.Variable;
import org.robolanes.VariableReference;

/**
 * What {@link ConcurrencyAnalysis} found in one sequence. In every pair, {@code first} is the action
 * declared earlier in the file and {@code second} the later one, where a diagnostic is reported.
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

	/** Two actions that may run at the same time although their definitions exclude each other. */
	public record ForbiddenOverlap(Action first, Action second, Exclusions.Declaration declaration) {
	}

	/** A variable used by two unordered actions, at least one of which writes it. */
	public record DataRace(Variable variable, Action first, boolean firstWrites, Action second, boolean secondWrites) {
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

	/** Two actions on one resource with no order between them. */
	public record UnorderedOnResource(ResourceComponent resource, Action first, Action second) {
	}

	/** {@code action after predecessor}, already implied because {@code predecessor} comes before {@code through}. */
	public record RedundantDependency(Action action, Action predecessor, Action through) {
	}

	/** Actions in a cycle, a forbidden overlap or a data race: the errors a lane diagram draws in red. */
	public Set<Action> actionsInConflict() {
		Set<Action> actions = new LinkedHashSet<>();
		cycles.forEach(cycle -> actions.addAll(cycle.actions()));
		forbiddenOverlaps.forEach(overlap -> {
			actions.add(overlap.first());
			actions.add(overlap.second());
		});
		dataRaces.forEach(race -> {
			actions.add(race.first());
			actions.add(race.second());
		});
		return actions;
	}
}

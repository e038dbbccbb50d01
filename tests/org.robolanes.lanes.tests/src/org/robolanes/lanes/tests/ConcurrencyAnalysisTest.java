package org.robolanes.lanes.tests;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Collectors;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.robolanes.Action;
import org.robolanes.ActionDefinition;
import org.robolanes.Argument;
import org.robolanes.ResourceComponent;
import org.robolanes.RobolanesFactory;
import org.robolanes.RobotClass;
import org.robolanes.Sequence;
import org.robolanes.Variable;
import org.robolanes.VariableReference;
import org.robolanes.analysis.ConcurrencyAnalysis;
import org.robolanes.analysis.ConcurrencyReport;
import org.robolanes.analysis.Exclusions;
import org.robolanes.analysis.VariableAccesses;

/**
 * The concurrency analysis on plain EMF models: the paper's Figure 1 by hand, and random sequences
 * (up to several 64-component blocks, with cycles) against a brute-force happens-before oracle.
 */
class ConcurrencyAnalysisTest {

	private static final RobolanesFactory MODEL = RobolanesFactory.eINSTANCE;

	private final ConcurrencyAnalysis analysis = new ConcurrencyAnalysis();

	@Test
	void figureOneOfThePaperHasOnlyTheImpliedEdgeFromAToE() {
		RobotClass demo = robotClass(3, 1);
		Sequence figure = sequence(demo);
		Action a = action(figure, "A", def(demo, 0, 0));
		Action b = action(figure, "B", def(demo, 1, 0));
		Action c = action(figure, "C", def(demo, 2, 0));
		Action d = action(figure, "D", def(demo, 0, 0), a, b);
		Action e = action(figure, "E", def(demo, 1, 0), a, c, d);
		ConcurrencyReport report = analysis.analyse(figure);
		assertEquals(List.of(new ConcurrencyReport.RedundantDependency(e, a, d)), report.redundantDependencies());
		assertTrue(report.cycles().isEmpty());
		assertTrue(report.unorderedOnResource().isEmpty(), "A before D on Alpha, B before E on Beta");
		assertTrue(report.forbiddenOverlaps().isEmpty());
	}

	@Test
	void aLongChainIsNeitherACycleNorAStackOverflow() {
		RobotClass robot = robotClass(1, 1);
		Sequence chain = sequence(robot);
		Action previous = null;
		for (int i = 0; i < 100_000; i++) {
			previous = previous == null ? action(chain, "a" + i, def(robot, 0, 0)) : action(chain, "a" + i, def(robot, 0, 0), previous);
		}
		ConcurrencyReport report = analysis.analyse(chain);
		assertTrue(report.cycles().isEmpty());
		assertTrue(report.unorderedOnResource().isEmpty());
	}

	@ParameterizedTest
	@ValueSource(ints = { 1, 2, 3, 5, 8, 13, 21, 34, 55, 89, 144, 233 })
	void randomSequencesAgreeWithABruteForceOracle(int seed) {
		Random random = new Random(seed);
		RobotClass robot = robotClass(4, 3);
		List<ActionDefinition> definitions = robot.getResources().stream().flatMap(r -> r.getActions().stream()).toList();
		for (int k = 0; k < 4; k++) {
			definitions.get(random.nextInt(definitions.size())).getNotSimultaneousWith()
					.add(random.nextBoolean() ? definitions.get(random.nextInt(definitions.size()))
							: robot.getResources().get(random.nextInt(robot.getResources().size())));
		}
		Sequence sequence = sequence(robot);
		List<Variable> variables = new ArrayList<>();
		for (int v = 0; v < 5; v++) {
			Variable variable = MODEL.createVariable();
			variable.setName("v" + v);
			if (v == 0) {
				variable.setInitialValue(MODEL.createIntLiteral());
			}
			sequence.getVariables().add(variable);
			variables.add(variable);
		}
		int n = 1 + random.nextInt(seed < 50 ? 40 : 300);
		for (int i = 0; i < n; i++) {
			Action action = action(sequence, "a" + i, definitions.get(random.nextInt(definitions.size())));
			for (int k = random.nextInt(4); k > 0 && i > 0; k--) {
				action.getAfter().add(sequence.getActions().get(Math.max(0, i - 1 - random.nextInt(Math.min(i, 12)))));
			}
			if (random.nextInt(4) == 0) {
				Argument argument = MODEL.createArgument();
				VariableReference read = MODEL.createVariableReference();
				read.setVariable(variables.get(random.nextInt(variables.size())));
				argument.setValue(read);
				action.getArguments().add(argument);
			}
			if (random.nextInt(5) == 0) {
				action.setResult(variables.get(random.nextInt(variables.size())));
			}
		}
		for (int k = random.nextInt(3); k > 0 && n > 2; k--) {
			sequence.getActions().get(random.nextInt(n / 2)).getAfter().add(sequence.getActions().get(n / 2 + random.nextInt(n - n / 2)));
		}
		ConcurrencyReport report = analysis.analyse(sequence);
		Oracle oracle = new Oracle(sequence);
		assertEquals(oracle.unorderedOnResource(), pairs(report.unorderedOnResource(), ConcurrencyReport.UnorderedOnResource::earlier,
				ConcurrencyReport.UnorderedOnResource::second, r -> ""));
		List<Integer> entries = report.unorderedOnResource().stream().map(r -> sequence.getActions().indexOf(r.second())).toList();
		assertEquals(entries.stream().distinct().sorted().toList(), entries, "one entry per action, in file order");
		assertEquals(oracle.forbiddenOverlaps(), pairs(report.forbiddenOverlaps(), ConcurrencyReport.ForbiddenOverlap::earlier,
				ConcurrencyReport.ForbiddenOverlap::second, overlap -> ""));
		assertEquals(oracle.dataRaces(),
				pairs(report.dataRaces(), ConcurrencyReport.DataRace::earlier, ConcurrencyReport.DataRace::second, r -> r.variable().getName() + ":"));
		for (ConcurrencyReport.DataRace race : report.dataRaces()) {
			assertEquals(VariableAccesses.write(race.second()) == race.variable(), race.secondWrites());
		}
		assertEquals(oracle.redundant(), keys(report.redundantDependencies(), r -> r.action().getName() + "<" + r.predecessor().getName()));
		assertEquals(oracle.uninitialized(), keys(report.uninitializedReads(), r -> r.reader().getName() + ":" + r.variable().getName()));
		assertEquals(oracle.cyclicComponents(), report.cycles().size());
		for (ConcurrencyReport.Cycle cycle : report.cycles()) {
			List<Action> actions = cycle.actions();
			for (int i = 0; i < actions.size(); i++) {
				Action next = actions.get((i + 1) % actions.size());
				assertTrue(next.getAfter().contains(actions.get(i)), "a real cycle: " + names(actions));
			}
		}
	}

	/** Happens-before by search from every action: slow, obviously right. */
	private static final class Oracle {
		private final List<Action> actions;
		private final boolean[][] hb;

		Oracle(Sequence sequence) {
			actions = sequence.getActions();
			int n = actions.size();
			hb = new boolean[n][n];
			for (int a = 0; a < n; a++) {
				List<Integer> stack = new ArrayList<>(List.of(a));
				while (!stack.isEmpty()) {
					int v = stack.remove(stack.size() - 1);
					for (int s = 0; s < n; s++) {
						if (!hb[a][s] && actions.get(s).getAfter().contains(actions.get(v))) {
							hb[a][s] = true;
							stack.add(s);
						}
					}
				}
			}
		}

		boolean onCycle(int a) {
			return hb[a][a];
		}

		boolean unordered(int a, int b) {
			return !hb[a][b] && !hb[b][a];
		}

		Set<String> unorderedOnResource() {
			return pairs((a, b) -> actions.get(a).getLane() == actions.get(b).getLane());
		}

		Set<String> forbiddenOverlaps() {
			return pairs((a, b) -> Exclusions.exclusive(actions.get(a).getDefinition(), actions.get(b).getDefinition()));
		}

		private Set<String> pairs(java.util.function.BiPredicate<Integer, Integer> related) {
			Set<String> result = new TreeSet<>();
			for (int a = 0; a < actions.size(); a++) {
				for (int b = a + 1; b < actions.size(); b++) {
					if (!onCycle(a) && !onCycle(b) && unordered(a, b) && related.test(a, b)) {
						result.add(actions.get(a).getName() + "|" + actions.get(b).getName());
					}
				}
			}
			return result;
		}

		Set<String> dataRaces() {
			Set<String> result = new TreeSet<>();
			for (int a = 0; a < actions.size(); a++) {
				for (int b = a + 1; b < actions.size(); b++) {
					if (onCycle(a) || onCycle(b) || !unordered(a, b)) {
						continue;
					}
					for (Variable v : accessed(a)) {
						if (accessed(b).contains(v) && (writes(a, v) || writes(b, v))) {
							result.add(v.getName() + ":" + actions.get(a).getName() + "|" + actions.get(b).getName());
						}
					}
				}
			}
			return result;
		}

		Set<String> redundant() {
			Set<String> result = new TreeSet<>();
			for (int s = 0; s < actions.size(); s++) {
				if (onCycle(s)) {
					continue;
				}
				List<Action> predecessors = actions.get(s).getAfter().stream().distinct().toList();
				for (Action x : predecessors) {
					int xi = actions.indexOf(x);
					if (xi == s || onCycle(xi)) {
						continue;
					}
					for (Action y : predecessors) {
						int yi = actions.indexOf(y);
						if (yi != xi && hb[xi][yi] && !hb[yi][xi]) {
							result.add(actions.get(s).getName() + "<" + x.getName());
						}
					}
				}
			}
			return result;
		}

		Set<String> uninitialized() {
			Set<String> result = new TreeSet<>();
			for (int r = 0; r < actions.size(); r++) {
				if (onCycle(r)) {
					continue;
				}
				for (Variable v : VariableAccesses.reads(actions.get(r)).keySet()) {
					boolean written = false;
					for (int w = 0; w < actions.size() && !written; w++) {
						written = w != r && !onCycle(w) && writes(w, v) && hb[w][r];
					}
					if (v.getInitialValue() == null && !written) {
						result.add(actions.get(r).getName() + ":" + v.getName());
					}
				}
			}
			return result;
		}

		int cyclicComponents() {
			Set<String> components = new TreeSet<>();
			for (int a = 0; a < actions.size(); a++) {
				if (onCycle(a)) {
					List<Integer> members = new ArrayList<>();
					for (int b = 0; b < actions.size(); b++) {
						if (a == b || hb[a][b] && hb[b][a]) {
							members.add(b);
						}
					}
					components.add(members.toString());
				}
			}
			return components.size();
		}

		private Set<Variable> accessed(int a) {
			Set<Variable> variables = new java.util.HashSet<>(VariableAccesses.reads(actions.get(a)).keySet());
			if (actions.get(a).getResult() != null) {
				variables.add(actions.get(a).getResult());
			}
			return variables;
		}

		private boolean writes(int a, Variable v) {
			return actions.get(a).getResult() == v;
		}
	}

	/** The pairs of findings given per later action: "prefix" + "earlier|later" for each action before it. */
	private static <T> Set<String> pairs(List<T> findings, java.util.function.Function<T, List<Action>> earlier,
			java.util.function.Function<T, Action> later, java.util.function.Function<T, String> prefix) {
		Set<String> result = new TreeSet<>();
		for (T finding : findings) {
			List<Action> before = earlier.apply(finding);
			Action action = later.apply(finding);
			List<Action> inFile = ((Sequence) action.eContainer()).getActions();
			assertTrue(!before.isEmpty() && before.stream().allMatch(a -> inFile.indexOf(a) < inFile.indexOf(action)), "earlier actions only");
			before.forEach(a -> result.add(prefix.apply(finding) + a.getName() + "|" + action.getName()));
		}
		return result;
	}

	private static <T> Set<String> keys(List<T> findings, java.util.function.Function<T, String> key) {
		return findings.stream().map(key).collect(Collectors.toCollection(TreeSet::new));
	}

	private static String names(List<Action> actions) {
		return actions.stream().map(Action::getName).collect(Collectors.joining(" -> "));
	}

	private static RobotClass robotClass(int resources, int actionsEach) {
		RobotClass robot = MODEL.createRobotClass();
		robot.setName("Robot");
		for (int r = 0; r < resources; r++) {
			ResourceComponent resource = MODEL.createResourceComponent();
			resource.setName("R" + r);
			for (int k = 0; k < actionsEach; k++) {
				ActionDefinition definition = MODEL.createActionDefinition();
				definition.setName("A" + k);
				resource.getActions().add(definition);
			}
			robot.getResources().add(resource);
		}
		return robot;
	}

	private static ActionDefinition def(RobotClass robot, int resource, int action) {
		return robot.getResources().get(resource).getActions().get(action);
	}

	private static Sequence sequence(RobotClass robot) {
		Sequence sequence = MODEL.createSequence();
		sequence.setName("S");
		sequence.setRobotClass(robot);
		return sequence;
	}

	private static Action action(Sequence sequence, String name, ActionDefinition definition, Action... after) {
		Action action = MODEL.createAction();
		action.setName(name);
		action.setDefinition(definition);
		action.getAfter().addAll(List.of(after));
		sequence.getActions().add(action);
		return action;
	}
}

package org.robolanes.analysis;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.robolanes.Action;
import org.robolanes.Argument;
import org.robolanes.Sequence;
import org.robolanes.Variable;
import org.robolanes.VariableReference;

/**
 * Checks the run log of a generated program against the run-time semantics of its sequence. The log
 * is one event per line, in the order the events happened (every generated executor writes it so):
 * <pre>
 * &lt;ms&gt; START &lt;action&gt; &lt;resource&gt; &lt;iteration&gt;
 * &lt;ms&gt; ARG &lt;action&gt; &lt;iteration&gt; &lt;parameter&gt; &lt;value&gt;
 * &lt;ms&gt; RESULT &lt;action&gt; &lt;iteration&gt; &lt;value&gt;
 * &lt;ms&gt; FINISH &lt;action&gt; &lt;resource&gt; &lt;iteration&gt;
 * # comment
 * </pre>
 * Line order, not the timestamps, is the evidence: an executor logs START once it holds its locks and
 * FINISH before it releases them. The checks:
 * <ol>
 * <li>every action ran exactly once per iteration, on its own resource;</li>
 * <li>none started before all its predecessors (of the same iteration) finished;</li>
 * <li>no two actions of one resource overlapped;</li>
 * <li>no two actions declared not simultaneous overlapped;</li>
 * <li>no action of iteration k+1 started before every action of iteration k finished;</li>
 * <li>an argument that names a variable got the value the variable's last writer stored (or, for a
 * variable nobody wrote yet, the same value as every earlier read).</li>
 * </ol>
 */
public final class RunLogChecker {

	private record Interval(Action action, int iteration, int start, int finish) {
		boolean overlaps(Interval other) {
			return start < other.finish && other.start < finish;
		}
	}

	private final Map<String, Action> actions = new LinkedHashMap<>();
	private final List<String> problems = new ArrayList<>();

	private RunLogChecker(Sequence sequence) {
		sequence.getActions().forEach(a -> actions.put(a.getName(), a));
	}

	/**
	 * The violations found in a log, as sentences naming the lines; empty if the run honoured the
	 * semantics. {@code iterations} is how many iterations the run was asked to do.
	 */
	public static List<String> check(Sequence sequence, List<String> log, int iterations) {
		RunLogChecker checker = new RunLogChecker(sequence);
		checker.run(log, iterations);
		return List.copyOf(checker.problems);
	}

	private void run(List<String> log, int iterations) {
		Map<String, Integer> starts = new LinkedHashMap<>();
		List<Interval> intervals = new ArrayList<>();
		Map<Variable, String> values = new HashMap<>();
		for (int i = 0; i < log.size(); i++) {
			int line = i + 1;
			String text = log.get(i).strip();
			if (text.isEmpty() || text.startsWith("#")) {
				continue;
			}
			String[] fields = text.split(" ");
			if (fields.length < 4) {
				problems.add("line " + line + ": not a log event: " + text);
				continue;
			}
			String event = fields[1];
			Action action = actions.get(fields[2]);
			if (action == null) {
				problems.add("line " + line + ": unknown action '" + fields[2] + "'");
				continue;
			}
			switch (event) {
				case "START", "FINISH" -> {
					if (fields.length != 5) {
						problems.add("line " + line + ": expected '<ms> " + event + " <action> <resource> <iteration>'");
						continue;
					}
					if (!fields[3].equals(action.getLane().getName())) {
						problems.add("line " + line + ": " + action.getName() + " ran on " + fields[3] + ", not on its resource "
								+ action.getLane().getName());
					}
					int iteration = Integer.parseInt(fields[4]);
					String key = action.getName() + "#" + iteration;
					if (event.equals("START")) {
						if (starts.putIfAbsent(key, line) != null) {
							problems.add("line " + line + ": " + action.getName() + " started twice in iteration " + iteration);
						}
					} else {
						Integer start = starts.get(key);
						if (start == null) {
							problems.add("line " + line + ": " + action.getName() + " finished in iteration " + iteration + " without starting");
						} else {
							intervals.add(new Interval(action, iteration, start, line));
						}
					}
				}
				case "ARG" -> checkArgument(action, text.split(" ", 6), line, values);
				case "RESULT" -> {
					// <ms> RESULT <action> <iteration> <value>: the value may contain spaces.
					String[] result = text.split(" ", 5);
					Variable written = VariableAccesses.write(action);
					if (result.length < 5) {
						problems.add("line " + line + ": expected '<ms> RESULT <action> <iteration> <value>'");
					} else if (written != null) {
						values.put(written, result[4]);
					}
				}
				default -> problems.add("line " + line + ": unknown event '" + event + "'");
			}
		}
		for (Map.Entry<String, Integer> start : starts.entrySet()) {
			String[] key = start.getKey().split("#");
			if (intervals.stream().noneMatch(r -> r.action().getName().equals(key[0]) && r.iteration() == Integer.parseInt(key[1]))) {
				problems.add("line " + start.getValue() + ": " + key[0] + " started in iteration " + key[1] + " but never finished");
			}
		}
		checkCompleteness(intervals, iterations);
		checkDependencies(intervals);
		checkOverlaps(intervals);
		checkIterationBarrier(intervals);
	}

	/** An argument naming a variable must carry the variable's current value. */
	private void checkArgument(Action action, String[] fields, int line, Map<Variable, String> values) {
		if (fields.length < 6) {
			problems.add("line " + line + ": expected '<ms> ARG <action> <iteration> <parameter> <value>'");
			return;
		}
		String parameter = fields[4];
		String value = fields[5];
		for (Argument argument : action.getArguments()) {
			if (argument.getParameter() != null && parameter.equals(argument.getParameter().getName())
					&& argument.getValue() instanceof VariableReference reference) {
				String expected = values.putIfAbsent(reference.getVariable(), value);
				if (expected != null && !sameValue(expected, value)) {
					problems.add("line " + line + ": " + action.getName() + " got " + parameter + " = " + value + ", but '"
							+ reference.getVariable().getName() + "' held " + expected);
				}
			}
		}
	}

	/** Equal as text, or as numbers (an int stored in a float variable may be written 3 or 3.0). */
	private static boolean sameValue(String a, String b) {
		if (a.equals(b)) {
			return true;
		}
		try {
			return Double.parseDouble(a) == Double.parseDouble(b);
		} catch (NumberFormatException notNumbers) {
			return false;
		}
	}

	private void checkCompleteness(List<Interval> intervals, int iterations) {
		for (int k = 0; k < iterations; k++) {
			for (Action action : actions.values()) {
				int iteration = k;
				long runs = intervals.stream().filter(r -> r.action() == action && r.iteration() == iteration).count();
				if (runs != 1) {
					problems.add(action.getName() + " ran " + runs + " times in iteration " + k + ", not once");
				}
			}
		}
		intervals.stream().filter(r -> r.iteration() < 0 || r.iteration() >= iterations).findFirst()
				.ifPresent(r -> problems.add("line " + r.start() + ": iteration " + r.iteration() + " of " + r.action().getName()
						+ " was not asked for (" + iterations + " iterations)"));
	}

	private void checkDependencies(List<Interval> intervals) {
		Map<String, Interval> byKey = new HashMap<>();
		intervals.forEach(r -> byKey.put(r.action().getName() + "#" + r.iteration(), r));
		for (Interval run : intervals) {
			for (Action predecessor : run.action().getAfter()) {
				Interval before = byKey.get(predecessor.getName() + "#" + run.iteration());
				if (before != null && before.finish() > run.start()) {
					problems.add("line " + run.start() + ": " + run.action().getName() + " started before its predecessor "
							+ predecessor.getName() + " finished (line " + before.finish() + "), iteration " + run.iteration());
				}
			}
		}
	}

	private void checkOverlaps(List<Interval> intervals) {
		for (int i = 0; i < intervals.size(); i++) {
			for (int j = i + 1; j < intervals.size(); j++) {
				Interval a = intervals.get(i);
				Interval b = intervals.get(j);
				if (!a.overlaps(b)) {
					continue;
				}
				if (a.action().getLane() == b.action().getLane()) {
					problems.add("lines " + Math.min(a.start(), b.start()) + "-" + Math.max(a.finish(), b.finish()) + ": "
							+ a.action().getName() + " and " + b.action().getName() + " overlapped on " + a.action().getLane().getName());
				} else if (Exclusions.exclusive(a.action().getDefinition(), b.action().getDefinition())) {
					problems.add("lines " + Math.min(a.start(), b.start()) + "-" + Math.max(a.finish(), b.finish()) + ": "
							+ a.action().getName() + " and " + b.action().getName() + " overlapped, but they must never run at the same time");
				}
			}
		}
	}

	private void checkIterationBarrier(List<Interval> intervals) {
		Map<Integer, Integer> lastFinish = new HashMap<>();
		intervals.forEach(r -> lastFinish.merge(r.iteration(), r.finish(), Math::max));
		for (Interval run : intervals) {
			Integer previous = lastFinish.get(run.iteration() - 1);
			if (previous != null && run.start() < previous) {
				problems.add("line " + run.start() + ": " + run.action().getName() + " of iteration " + run.iteration()
						+ " started before iteration " + (run.iteration() - 1) + " finished (line " + previous + ")");
			}
		}
	}
}

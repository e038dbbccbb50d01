package org.robolanes.analysis.timing;

import java.util.List;

import org.robolanes.Action;
import org.robolanes.analysis.ConcurrencyReport.UnorderedOnResource;
import org.robolanes.analysis.DependencyGraph;

/**
 * Bounds on how long one iteration can take, whatever durations in their ranges the actions take
 * and whatever order the resources pick among waiting actions.
 * <ul>
 * <li>Lower: no run is shorter than its longest dependency chain, nor than the busiest resource's
 * work, both with the shortest durations.</li>
 * <li>Upper: an action waits for its resource only while an action unordered with it runs there
 * (predecessors finished before it was ready; successors cannot start before it), and each of those
 * at most once. So it finishes at the latest by its predecessors' latest finish plus its own longest
 * duration plus the longest durations of those unordered rivals: the longest chain with those
 * weights. When every resource's actions are ordered, that is exactly the run with the longest
 * durations. (Simply simulating with the longest durations is no bound: a longer action can change
 * who gets a resource first and so shorten a run.)</li>
 * </ul>
 */
public record MakespanBounds(double lower, double upper) {

	public static MakespanBounds of(Timeline timeline, TimeRange[] ranges, List<UnorderedOnResource> unordered) {
		int n = timeline.size();
		double[] shortest = new double[n];
		double[] worst = new double[n];
		double[] work = new double[timeline.lanes().size()];
		for (int i = 0; i < n; i++) {
			shortest[i] = ranges[i].minimum();
			worst[i] = ranges[i].maximum();
			work[timeline.laneOf(i)] += ranges[i].minimum();
		}
		DependencyGraph graph = timeline.graph();
		for (UnorderedOnResource rivals : unordered) {
			int b = graph.indexOf(rivals.second());
			for (Action earlier : rivals.earlier()) {
				int a = graph.indexOf(earlier);
				worst[a] += ranges[b].maximum();
				worst[b] += ranges[a].maximum();
			}
		}
		double busiest = 0;
		for (double w : work) {
			busiest = Math.max(busiest, w);
		}
		return new MakespanBounds(Math.max(longestChain(graph, shortest), busiest), longestChain(graph, worst));
	}

	/** The longest path through the (acyclic) dependency graph, with the given weights per action. */
	static double longestChain(DependencyGraph graph, double[] weight) {
		int n = graph.size();
		int[] waiting = new int[n];
		int[] order = new int[n];
		int tail = 0;
		for (int i = 0; i < n; i++) {
			waiting[i] = graph.predecessors(i).length;
			if (waiting[i] == 0) {
				order[tail++] = i;
			}
		}
		double[] finish = new double[n];
		double longest = 0;
		for (int head = 0; head < tail; head++) {
			int a = order[head];
			double begin = 0;
			for (int p : graph.predecessors(a)) {
				begin = Math.max(begin, finish[p]);
			}
			finish[a] = begin + weight[a];
			longest = Math.max(longest, finish[a]);
			for (int s : graph.successors(a)) {
				if (--waiting[s] == 0) {
					order[tail++] = s;
				}
			}
		}
		return longest;
	}
}

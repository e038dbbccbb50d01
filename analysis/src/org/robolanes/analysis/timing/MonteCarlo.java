package org.robolanes.analysis.timing;

import java.util.SplittableRandom;
import java.util.stream.IntStream;

/**
 * The makespan distribution when every action takes a duration drawn uniformly from its range,
 * afresh in every iteration of every run. Run {@code r} draws from its own generator, split off the
 * seed's in order, so the result depends on the seed only, not on how many cores share the runs.
 */
public record MonteCarlo(int runs, long seed, double minimum, double median, double p95, double maximum) {

	public static MonteCarlo of(Timeline timeline, TimeRange[] ranges, int iterations, int runs, long seed) {
		SplittableRandom root = new SplittableRandom(seed);
		SplittableRandom[] generators = new SplittableRandom[runs];
		for (int r = 0; r < runs; r++) {
			generators[r] = root.split();
		}
		double[] makespans = IntStream.range(0, runs).parallel().mapToDouble(r -> {
			double total = 0;
			double[] duration = new double[ranges.length];
			for (int k = 0; k < iterations; k++) {
				for (int i = 0; i < ranges.length; i++) {
					TimeRange range = ranges[i];
					duration[i] = range.isFixed() ? range.minimum() : generators[r].nextDouble(range.minimum(), range.maximum());
				}
				total += timeline.run(duration).makespan();
			}
			return total;
		}).sorted().toArray();
		return new MonteCarlo(runs, seed, makespans[0], quantile(makespans, 0.5), quantile(makespans, 0.95), makespans[runs - 1]);
	}

	/** The nearest-rank quantile of sorted values. */
	private static double quantile(double[] sorted, double q) {
		int rank = (int) Math.ceil(q * sorted.length);
		return sorted[Math.max(0, Math.min(sorted.length, rank) - 1)];
	}
}

package org.robolanes.design;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/**
 * Stands in for Sirius's ViewpointRegistry, with the members the plug-in calls: a shared instance,
 * {@code registerFromPlugin(String)} returning the viewpoints it loaded, {@code disposeFromPlugin} of one.
 */
public final class FakeViewpointRegistry {

	/** A viewpoint as the fake registry hands it out. */
	public record FakeViewpoint(String name) {
	}

	static final Set<FakeViewpoint> VIEWPOINTS = Set.of(new FakeViewpoint("RoboLanes"), new FakeViewpoint("Other"));
	static final List<String> registered = new ArrayList<>();
	static final List<FakeViewpoint> disposed = new ArrayList<>();

	private static final FakeViewpointRegistry INSTANCE = new FakeViewpointRegistry();

	public static FakeViewpointRegistry getInstance() {
		return INSTANCE;
	}

	public Set<FakeViewpoint> registerFromPlugin(String path) {
		registered.add(path);
		return VIEWPOINTS;
	}

	public void disposeFromPlugin(FakeViewpoint viewpoint) {
		disposed.add(viewpoint);
	}

	static void reset() {
		registered.clear();
		disposed.clear();
	}
}

package org.robolanes.design;

import java.util.Set;

/** A registry whose registration fails, as Sirius's does on a specification it cannot load. */
public final class FailingViewpointRegistry {

	public static FailingViewpointRegistry getInstance() {
		return new FailingViewpointRegistry();
	}

	public Set<Object> registerFromPlugin(String path) {
		throw new IllegalStateException("cannot load " + path);
	}
}

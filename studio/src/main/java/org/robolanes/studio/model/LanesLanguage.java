package org.robolanes.studio.model;

import org.robolanes.lanes.ide.LanesIdeSetup;

import com.google.inject.Injector;

/**
 * The sequence language as the studio uses it: set up once per process with its IDE services (the
 * change serializer that turns diagram edits into small text changes) as the registered injector.
 */
public final class LanesLanguage {

	private static Injector injector;

	private LanesLanguage() {
	}

	public static synchronized Injector injector() {
		if (injector == null) {
			injector = new LanesIdeSetup().createInjectorAndDoEMFRegistration();
		}
		return injector;
	}
}

package org.robolanes.design;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;

import org.eclipse.core.runtime.ILogListener;
import org.eclipse.core.runtime.IStatus;
import org.eclipse.core.runtime.Platform;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.osgi.framework.Bundle;
import org.osgi.framework.BundleContext;
import org.osgi.framework.FrameworkUtil;

/** The plug-in's start and stop against stand-in registries, and against the real runtime, which has no Sirius. */
class RegistrationTest {

	private final Bundle bundle = FrameworkUtil.getBundle(RoboLanesDesignPlugin.class);
	private final List<IStatus> logged = new ArrayList<>();
	private final ILogListener listener = (status, plugin) -> {
		if (RoboLanesDesignPlugin.PLUGIN_ID.equals(status.getPlugin())) {
			logged.add(status);
		}
	};

	@BeforeEach
	void listen() {
		FakeViewpointRegistry.reset();
		Platform.addLogListener(listener);
	}

	@AfterEach
	void stopListening() {
		Platform.removeLogListener(listener);
	}

	private BundleContext context() {
		BundleContext context = bundle.getBundleContext();
		assertNotNull(context, "org.robolanes.design is not started");
		return context;
	}

	@Test
	void startRegistersThePluginsViewpointFileAndStopDisposesWhatWasRegistered() throws Exception {
		RoboLanesDesignPlugin plugin = new RoboLanesDesignPlugin(FakeViewpointRegistry.class.getName());
		plugin.start(context());
		assertEquals(List.of("org.robolanes.design/description/robolanes.odesign"), FakeViewpointRegistry.registered);
		assertTrue(FakeViewpointRegistry.disposed.isEmpty());

		plugin.stop(context());
		assertEquals(FakeViewpointRegistry.VIEWPOINTS, Set.copyOf(FakeViewpointRegistry.disposed));
		assertEquals(FakeViewpointRegistry.VIEWPOINTS.size(), FakeViewpointRegistry.disposed.size(), "each viewpoint disposed once");
		assertEquals(1, FakeViewpointRegistry.registered.size(), "stop registers nothing");
		assertTrue(logged.isEmpty(), () -> "logged: " + logged);
	}

	@Test
	void theRegisteredPathIsTheSpecificationInsideThisBundle() {
		String path = RoboLanesDesignPlugin.VIEWPOINTS_PATH;
		assertTrue(path.startsWith(bundle.getSymbolicName() + "/"), path);
		assertNotNull(bundle.getEntry(path.substring(bundle.getSymbolicName().length())), path + " is not in the bundle");
	}

	@Test
	void withoutSiriusStartLogsOneClearWarningAndSucceeds() throws Exception {
		assertNull(Platform.getBundle("org.eclipse.sirius"), "this test runtime must not contain Sirius");
		RoboLanesDesignPlugin plugin = new RoboLanesDesignPlugin();
		plugin.start(context());
		plugin.stop(context());
		assertEquals(1, logged.size(), () -> "logged: " + logged);
		IStatus status = logged.get(0);
		assertEquals(IStatus.WARNING, status.getSeverity());
		assertTrue(status.getMessage().startsWith("Sirius is not installed, so the RoboLanes viewpoint (Lane Diagram) is not available."),
				status.getMessage());
		assertNull(status.getException(), "a user sees no stack trace");
	}

	@Test
	void aRegistrationThatFailsIsLoggedAsOneSentenceAndDoesNotStopThePlugin() throws Exception {
		RoboLanesDesignPlugin plugin = new RoboLanesDesignPlugin(FailingViewpointRegistry.class.getName());
		plugin.start(context());
		plugin.stop(context());
		assertEquals(1, logged.size(), () -> "logged: " + logged);
		IStatus status = logged.get(0);
		assertEquals(IStatus.ERROR, status.getSeverity());
		assertEquals("Sirius could not register the RoboLanes viewpoint from org.robolanes.design/description/robolanes.odesign "
				+ "(IllegalStateException: cannot load org.robolanes.design/description/robolanes.odesign).", status.getMessage());
		assertNull(status.getException());
	}
}

package org.robolanes.design;

import java.util.Optional;
import java.util.Set;

import org.eclipse.core.runtime.ILog;
import org.eclipse.core.runtime.Plugin;
import org.osgi.framework.BundleContext;

/**
 * Registers the RoboLanes viewpoint with Sirius when the plug-in starts and withdraws it when the
 * plug-in stops. Sirius starts the plug-in through the {@code org.eclipse.sirius.componentization}
 * extension in plugin.xml (lazy activation: loading this class starts it).
 * <p>
 * Sirius is an optional dependency, so that the plug-in also installs and starts where Sirius is
 * missing: then it only logs that the viewpoint is unavailable.
 */
public class RoboLanesDesignPlugin extends Plugin {

	public static final String PLUGIN_ID = "org.robolanes.design";

	/** The viewpoint specification, as Sirius wants it: plug-in id, then the path inside the plug-in. */
	public static final String VIEWPOINTS_PATH = PLUGIN_ID + "/description/robolanes.odesign";

	private final String registryClassName;
	private Optional<SiriusViewpointRegistry> registry = Optional.empty();
	private Set<?> viewpoints = Set.of();

	public RoboLanesDesignPlugin() {
		this(SiriusViewpointRegistry.CLASS_NAME);
	}

	/** Looks up the registry under another class name: tests put a stand-in for Sirius's registry there. */
	RoboLanesDesignPlugin(String registryClassName) {
		this.registryClassName = registryClassName;
	}

	@Override
	public void start(BundleContext context) throws Exception {
		super.start(context);
		ILog log = getLog();
		registry = SiriusViewpointRegistry.find(getClass().getClassLoader(), registryClassName, log);
		registry.ifPresent(sirius -> viewpoints = sirius.registerFromPlugin(VIEWPOINTS_PATH, log));
	}

	@Override
	public void stop(BundleContext context) throws Exception {
		registry.ifPresent(sirius -> sirius.disposeFromPlugin(viewpoints, getLog()));
		viewpoints = Set.of();
		registry = Optional.empty();
		super.stop(context);
	}
}

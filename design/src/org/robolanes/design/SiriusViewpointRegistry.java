package org.robolanes.design;

import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.util.Arrays;
import java.util.Optional;
import java.util.Set;

import org.eclipse.core.runtime.ILog;

/**
 * Sirius's {@code ViewpointRegistry}, reached by reflection through this bundle's class loader (which
 * sees Sirius through an optional import): there is no compile-time link to Sirius, so the bundle
 * builds, resolves and starts without it. Every failure is logged as one sentence, never thrown:
 * a viewpoint that cannot be registered must not stop the plug-in.
 */
final class SiriusViewpointRegistry {

	static final String CLASS_NAME = "org.eclipse.sirius.business.api.componentization.ViewpointRegistry";

	private final Class<?> registryClass;
	private final Object registry;

	private SiriusViewpointRegistry(Class<?> registryClass, Object registry) {
		this.registryClass = registryClass;
		this.registry = registry;
	}

	/** The shared registry, or nothing (and a logged reason) when Sirius is not installed or not usable. */
	static Optional<SiriusViewpointRegistry> find(ClassLoader loader, String className, ILog log) {
		try {
			Class<?> registryClass = Class.forName(className, true, loader);
			return Optional.of(new SiriusViewpointRegistry(registryClass, registryClass.getMethod("getInstance").invoke(null)));
		} catch (ClassNotFoundException notInstalled) {
			log.warn("Sirius is not installed, so the RoboLanes viewpoint (Lane Diagram) is not available. "
					+ "Install Sirius to draw .lanes sequences as lane diagrams.");
		} catch (ReflectiveOperationException | LinkageError unusable) {
			log.error("The RoboLanes viewpoint cannot be registered: Sirius's viewpoint registry (" + className
					+ ") could not be reached (" + reason(unusable) + ").");
		}
		return Optional.empty();
	}

	/** Registers the viewpoints of a plug-in's .odesign file; returns them, to dispose of them later. */
	Set<?> registerFromPlugin(String path, ILog log) {
		try {
			Object viewpoints = registryClass.getMethod("registerFromPlugin", String.class).invoke(registry, path);
			return viewpoints instanceof Set<?> set ? Set.copyOf(set) : Set.of();
		} catch (ReflectiveOperationException failed) {
			log.error("Sirius could not register the RoboLanes viewpoint from " + path + " (" + reason(failed) + ").");
			return Set.of();
		}
	}

	/** Withdraws viewpoints registered by {@link #registerFromPlugin}; Sirius takes them one at a time. */
	void disposeFromPlugin(Set<?> viewpoints, ILog log) {
		for (Object viewpoint : viewpoints) {
			try {
				disposeMethodFor(viewpoint).invoke(registry, viewpoint);
			} catch (ReflectiveOperationException failed) {
				log.error("Sirius could not withdraw a RoboLanes viewpoint (" + reason(failed) + ").");
			}
		}
	}

	/** {@code disposeFromPlugin(Viewpoint)}, found by name: the Viewpoint type is Sirius's, unknown here. */
	private Method disposeMethodFor(Object viewpoint) throws NoSuchMethodException {
		return Arrays.stream(registryClass.getMethods())
				.filter(m -> m.getName().equals("disposeFromPlugin") && m.getParameterCount() == 1 && m.getParameterTypes()[0].isInstance(viewpoint))
				.findFirst().orElseThrow(() -> new NoSuchMethodException(registryClass.getName() + ".disposeFromPlugin(" + viewpoint.getClass().getName() + ")"));
	}

	private static String reason(Throwable failure) {
		Throwable cause = failure instanceof InvocationTargetException invocation && invocation.getCause() != null ? invocation.getCause() : failure;
		return cause.getClass().getSimpleName() + (cause.getMessage() == null ? "" : ": " + cause.getMessage());
	}
}

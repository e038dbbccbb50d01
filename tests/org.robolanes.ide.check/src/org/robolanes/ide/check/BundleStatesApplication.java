package org.robolanes.ide.check;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.eclipse.equinox.app.IApplication;
import org.eclipse.equinox.app.IApplicationContext;
import org.osgi.framework.Bundle;
import org.osgi.framework.BundleException;
import org.osgi.framework.FrameworkUtil;
import org.osgi.framework.wiring.BundleRevision;

/**
 * {@code -application org.robolanes.ide.check.bundlestates -report FILE}: starts every RoboLanes
 * bundle of the running Eclipse and writes one line per bundle, {@code name version STATE}, followed
 * by the reason when it could not start. Bundles of the platform that did not resolve are listed too,
 * because an installation that breaks the IDE is no installation. Exit code 0 only if nothing failed.
 */
public final class BundleStatesApplication implements IApplication {

	private static final String ROBOLANES = "org.robolanes.";

	@Override
	public Object start(IApplicationContext context) throws IOException {
		Path report = reportFile((String[]) context.getArguments().get(IApplicationContext.APPLICATION_ARGS));
		Bundle self = FrameworkUtil.getBundle(getClass());
		List<String> lines = new ArrayList<>();
		boolean healthy = true;
		for (Bundle bundle : self.getBundleContext().getBundles()) {
			String name = bundle.getSymbolicName();
			if (bundle.equals(self) || name == null) {
				continue;
			}
			boolean ours = name.startsWith(ROBOLANES);
			String problem = ours || bundle.getState() == Bundle.INSTALLED ? start(bundle) : null;
			if (problem != null) {
				healthy = false;
			}
			if (ours || problem != null) {
				lines.add(name + " " + bundle.getVersion() + " " + stateName(bundle.getState())
						+ (problem == null ? "" : ": " + problem));
			}
		}
		lines.sort(null);
		Path temporary = Files.createTempFile(report.toAbsolutePath().getParent(), ".bundle-states", ".tmp");
		Files.write(temporary, lines, StandardCharsets.UTF_8);
		Files.move(temporary, report, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
		lines.forEach(System.out::println);
		return healthy ? EXIT_OK : Integer.valueOf(1);
	}

	/**
	 * Starts the bundle as the workbench would on first use; the failure's message otherwise (for a
	 * bundle that did not resolve, Equinox names the missing requirement).
	 */
	private static String start(Bundle bundle) {
		if (isFragment(bundle)) {
			return bundle.getState() == Bundle.INSTALLED ? "fragment not resolved" : null;
		}
		try {
			bundle.start(Bundle.START_TRANSIENT);
			return null;
		} catch (BundleException | RuntimeException e) {
			return e.getMessage().replace('\n', ' ');
		}
	}

	private static boolean isFragment(Bundle bundle) {
		BundleRevision revision = bundle.adapt(BundleRevision.class);
		return revision != null && (revision.getTypes() & BundleRevision.TYPE_FRAGMENT) != 0;
	}

	private static String stateName(int state) {
		return switch (state) {
			case Bundle.INSTALLED -> "INSTALLED";
			case Bundle.RESOLVED -> "RESOLVED";
			case Bundle.STARTING -> "STARTING";
			case Bundle.STOPPING -> "STOPPING";
			case Bundle.ACTIVE -> "ACTIVE";
			default -> "UNINSTALLED";
		};
	}

	private static Path reportFile(String[] arguments) {
		List<String> list = arguments == null ? List.of() : Arrays.asList(arguments);
		int index = list.indexOf("-report");
		if (index < 0 || index + 1 >= list.size()) {
			throw new IllegalArgumentException("Usage: -application org.robolanes.ide.check.bundlestates -report FILE");
		}
		return Path.of(list.get(index + 1));
	}

	@Override
	public void stop() {
		// The report is written in one go; there is nothing to interrupt.
	}
}

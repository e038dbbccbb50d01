package org.robolanes.cli;

import java.io.InputStream;
import java.io.OutputStream;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;

import org.eclipse.lsp4j.jsonrpc.Launcher;
import org.eclipse.lsp4j.services.LanguageClient;
import org.eclipse.xtext.ide.ExecutorServiceProvider;
import org.eclipse.xtext.ide.server.ILanguageServerShutdownAndExitHandler;
import org.eclipse.xtext.ide.server.LanguageServerImpl;
import org.eclipse.xtext.ide.server.ServerModule;

import com.google.inject.Guice;
import com.google.inject.Injector;
import com.google.inject.util.Modules;

/**
 * Xtext's language server for both RoboLanes languages, connected to one client by a pair of streams.
 * Xtext's {@link ServerModule} finds the languages as {@code ISetup} services: the IDE setups listed in
 * the generated {@code META-INF/services/org.eclipse.xtext.ISetup} of each IDE bundle, merged into the
 * jar by the shade plugin. This does what Xtext's {@code ServerLauncher} does, but ends when the
 * client exits instead of calling {@code System.exit}, so that the command returns its exit code.
 */
final class LanguageServerSession {

	private final Future<Void> listening;
	private final ClientExit exit;
	private final ExecutorServiceProvider threads;

	private LanguageServerSession(Future<Void> listening, ClientExit exit, ExecutorServiceProvider threads) {
		this.listening = listening;
		this.exit = exit;
		this.threads = threads;
	}

	static LanguageServerSession start(InputStream in, OutputStream out) {
		ClientExit exit = new ClientExit();
		Injector injector = Guice.createInjector(Modules.override(new ServerModule())
				.with(binder -> {
					binder.bind(LanguageServerImpl.class).to(RoboLanesLanguageServer.class);
					binder.bind(ILanguageServerShutdownAndExitHandler.class).toInstance(exit);
				}));
		LanguageServerImpl server = injector.getInstance(LanguageServerImpl.class);
		// Validating messages answers a malformed request with an error instead of failing inside Xtext.
		Launcher<LanguageClient> launcher = Launcher.createLauncher(server, LanguageClient.class, in, out, true, null);
		server.connect(launcher.getRemoteProxy());
		Future<Void> listening = launcher.startListening();
		exit.onExit(() -> listening.cancel(true));
		return new LanguageServerSession(listening, exit, injector.getInstance(ExecutorServiceProvider.class));
	}

	/** Waits until the client sends {@code exit} or closes the stream; returns LSP's exit code. */
	int awaitExit() throws InterruptedException {
		try {
			listening.get();
		} catch (CancellationException exitRequested) {
			// The client sent exit.
		} catch (ExecutionException streamFailed) {
			// The client went away; nothing is left to answer.
		} finally {
			threads.dispose();
		}
		return exit.code();
	}

	/** LSP's shutdown request and exit notification, as the session's end and exit code. */
	private static final class ClientExit implements ILanguageServerShutdownAndExitHandler {

		private volatile boolean shutdownRequested;
		private volatile Runnable stopListening = () -> {
		};

		void onExit(Runnable stop) {
			stopListening = stop;
		}

		@Override
		public void shutdown() {
			shutdownRequested = true;
		}

		@Override
		public void exit() {
			stopListening.run();
		}

		int code() {
			return shutdownRequested ? Main.OK : 1;
		}
	}
}

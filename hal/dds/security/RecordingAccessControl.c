/* nurbsd's access-control plugin for Cyclone DDS: Cyclone's builtin access control (Debian's
 * libdds_security_ac, which does every check) with two of its calls watched, so the daemon can
 * tell who wrote a command from the certificate the peer authenticated with:
 *   validate_remote_permissions gets the peer's authenticated credential (its certificate, c.id)
 *     and hands out a permissions handle when the signed permissions match that certificate;
 *   check_remote_participant ties that handle to the participant's GUID once it is let in.
 * Only then is the subject recorded (hal/dds/PeerSubjects). Loaded through dds.sec.access.library.*.
 * C, because Cyclone's security plugin headers are C only. */
#include <dlfcn.h>
#include <pthread.h>
#include <string.h>

#include <openssl/bio.h>
#include <openssl/pem.h>
#include <openssl/x509.h>

#include "dds/security/dds_security_api.h"

#ifndef NURBSD_DDS_SECURITY_PLUGINS
#error "NURBSD_DDS_SECURITY_PLUGINS: the folder of Cyclone's DDS Security plugins"
#endif

void nurbsd_record_peer_subject(const unsigned char *prefix, const char *subject);

#define PENDING 256 /* handshakes between permissions and participant check */
#define SUBJECT_CHARS 256

static struct {
  pthread_mutex_t mutex;
  void *library;
  plugin_init init;
  int (*finalize)(void *);
  DDS_Security_access_control_validate_remote_permissions validate_remote_permissions;
  DDS_Security_access_control_check_remote_participant check_remote_participant;
  struct { DDS_Security_PermissionsHandle handle; char subject[SUBJECT_CHARS]; } pending[PENDING];
  unsigned next;
} builtin = {.mutex = PTHREAD_MUTEX_INITIALIZER};

/* "CN=...,O=...,C=..." (RFC 2253, as the permissions grant writes it) of a PEM certificate. */
static void certificate_subject(const char *pem, char *subject, size_t size) {
  subject[0] = '\0';
  BIO *in = BIO_new_mem_buf(pem, -1);
  X509 *certificate = in ? PEM_read_bio_X509(in, NULL, NULL, NULL) : NULL;
  if (certificate) {
    BIO *out = BIO_new(BIO_s_mem());
    X509_NAME_print_ex(out, X509_get_subject_name(certificate), 0, XN_FLAG_RFC2253);
    char *text = NULL;
    long length = BIO_get_mem_data(out, &text);
    if (length > 0) {
      size_t n = (size_t)length < size - 1 ? (size_t)length : size - 1;
      memcpy(subject, text, n);
      subject[n] = '\0';
    }
    BIO_free(out);
    X509_free(certificate);
  }
  BIO_free(in);
}

static const char *property(const DDS_Security_DataHolder *holder, const char *name) {
  if (holder == NULL) return NULL;
  for (uint32_t i = 0; i < holder->properties._length; i++) {
    const DDS_Security_Property_t *p = &holder->properties._buffer[i];
    if (p->name != NULL && strcmp(p->name, name) == 0) return p->value;
  }
  return NULL;
}

static DDS_Security_PermissionsHandle validate_remote_permissions(
    dds_security_access_control *instance, const dds_security_authentication *auth_plugin,
    const DDS_Security_IdentityHandle local_identity_handle, const DDS_Security_IdentityHandle remote_identity_handle,
    const DDS_Security_PermissionsToken *remote_permissions_token,
    const DDS_Security_AuthenticatedPeerCredentialToken *remote_credential_token, DDS_Security_SecurityException *ex) {
  DDS_Security_PermissionsHandle handle =
      builtin.validate_remote_permissions(instance, auth_plugin, local_identity_handle, remote_identity_handle,
                                          remote_permissions_token, remote_credential_token, ex);
  const char *pem = property(remote_credential_token, "c.id");
  if (handle != DDS_SECURITY_HANDLE_NIL && pem != NULL) {
    char subject[SUBJECT_CHARS];
    certificate_subject(pem, subject, sizeof subject);
    pthread_mutex_lock(&builtin.mutex);
    unsigned slot = builtin.next++ % PENDING;
    builtin.pending[slot].handle = handle;
    memcpy(builtin.pending[slot].subject, subject, sizeof subject);
    pthread_mutex_unlock(&builtin.mutex);
  }
  return handle;
}

static DDS_Security_boolean check_remote_participant(
    dds_security_access_control *instance, const DDS_Security_PermissionsHandle permissions_handle,
    const DDS_Security_DomainId domain_id, const DDS_Security_ParticipantBuiltinTopicDataSecure *participant_data,
    DDS_Security_SecurityException *ex) {
  DDS_Security_boolean allowed =
      builtin.check_remote_participant(instance, permissions_handle, domain_id, participant_data, ex);
  if (!allowed || participant_data == NULL) return allowed;
  char subject[SUBJECT_CHARS] = "";
  pthread_mutex_lock(&builtin.mutex);
  for (unsigned i = 0; i < PENDING; i++) {
    if (builtin.pending[i].handle == permissions_handle) memcpy(subject, builtin.pending[i].subject, sizeof subject);
  }
  pthread_mutex_unlock(&builtin.mutex);
  if (subject[0] != '\0') {
    /* The key holds the GUID prefix as three 32-bit words in host order; dds_guid_t in network order. */
    unsigned char prefix[12];
    for (int i = 0; i < 3; i++) {
      uint32_t word = participant_data->key[i];
      prefix[4 * i + 0] = (unsigned char)(word >> 24);
      prefix[4 * i + 1] = (unsigned char)(word >> 16);
      prefix[4 * i + 2] = (unsigned char)(word >> 8);
      prefix[4 * i + 3] = (unsigned char)word;
    }
    nurbsd_record_peer_subject(prefix, subject);
  }
  return allowed;
}

static int load_builtin(void) {
  if (builtin.library != NULL) return 1;
  builtin.library = dlopen(NURBSD_DDS_SECURITY_PLUGINS "/libdds_security_ac.so", RTLD_NOW | RTLD_LOCAL);
  if (builtin.library == NULL) return 0;
  builtin.init = (plugin_init)dlsym(builtin.library, "init_access_control");
  builtin.finalize = (int (*)(void *))dlsym(builtin.library, "finalize_access_control");
  return builtin.init != NULL && builtin.finalize != NULL;
}

__attribute__((visibility("default"))) int init_access_control(const char *argument, void **context,
                                                               struct ddsi_domaingv *gv) {
  pthread_mutex_lock(&builtin.mutex);
  int loaded = load_builtin();
  pthread_mutex_unlock(&builtin.mutex);
  if (!loaded) return -1;
  int result = builtin.init(argument, context, gv);
  if (result != 0 || *context == NULL) return result;
  dds_security_access_control *plugin = *context;
  pthread_mutex_lock(&builtin.mutex);
  if (builtin.validate_remote_permissions == NULL) {
    builtin.validate_remote_permissions = plugin->validate_remote_permissions;
    builtin.check_remote_participant = plugin->check_remote_participant;
  }
  pthread_mutex_unlock(&builtin.mutex);
  plugin->validate_remote_permissions = validate_remote_permissions;
  plugin->check_remote_participant = check_remote_participant;
  return 0;
}

__attribute__((visibility("default"))) int finalize_access_control(void *context) { return builtin.finalize(context); }
